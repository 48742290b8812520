// handpick-kinematics: forward and inverse kinematics of the configured arm from the shell.
//   handpick-kinematics fk θ1 θ2 θ3 θ4               (degrees)
//   handpick-kinematics ik X Y Z [--pitch DEG] [--from θ1,θ2,θ3,θ4] [--candidates]  (metres)
// --json prints machine-readable results; exit code 3 means the target is unreachable.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "robot_server/tools/kinematics/kinematics_report.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"
#include "shared/kinematics/inverse_kinematics.h"

namespace handpick::tools {
namespace {

using kinematics::DegToRad;
using kinematics::JointVector;

struct Request {
  app::CommonFlags common;
  bool json = false;
  std::vector<double> fk_joints_deg;
  std::vector<double> ik_position_m;
  std::optional<double> ik_pitch_deg;
  std::string ik_from_deg = "0,0,0,0";
  bool ik_candidates = false;
};

int RunForward(const kinematics::ArmModel& arm, const Request& request) {
  JointVector joints;
  for (int i = 0; i < kinematics::kJointCount; ++i) joints[i] = DegToRad(request.fk_joints_deg[i]);
  if (!joints.allFinite()) throw std::invalid_argument("fk: every joint angle must be finite");
  const kinematics::ArmPose pose = arm.ForwardPose(joints);
  std::cout << (request.json ? ForwardJson(joints, pose).dump() + "\n" : ForwardText(joints, pose));
  return app::kExitOk;
}

int RunInverse(const kinematics::ArmModel& arm, const Request& request) {
  const JointVector from = ParseJointListDeg(request.ik_from_deg, "--from");
  kinematics::IkTarget target;
  target.position_m = {request.ik_position_m[0], request.ik_position_m[1],
                       request.ik_position_m[2]};
  target.approach_pitch_rad =
      request.ik_pitch_deg ? DegToRad(*request.ik_pitch_deg) : arm.default_approach_pitch_rad();
  const kinematics::IkResult result = kinematics::InverseKinematics(arm).Solve(target, from);
  std::cout << (request.json ? InverseJson(result, request.ik_candidates).dump() + "\n"
                             : InverseText(result, request.ik_candidates));
  if (result.ok()) return app::kExitOk;
  return result.status == kinematics::IkStatus::kInvalidInput ? app::kExitUsage
                                                              : app::kExitUnreachable;
}

void AddSubcommands(CLI::App& app, Request& request) {
  CLI::App* fk = app.add_subcommand("fk", "Gripper position and pitch for joint angles (degrees)");
  fk->add_option("joints", request.fk_joints_deg, "waist shoulder elbow wrist_pitch, degrees")
      ->expected(4)
      ->required();
  CLI::App* ik = app.add_subcommand("ik", "Joint angles for a gripper position (metres)");
  ik->add_option("position", request.ik_position_m, "X Y Z in the base frame, metres")
      ->expected(3)
      ->required();
  ik->add_option("--pitch", request.ik_pitch_deg,
                 "Approach pitch θ2+θ3+θ4, degrees (default from the config; 0 = horizontal)");
  ik->add_option(
        "--from", request.ik_from_deg,
        "Current joints waist,shoulder,elbow,wrist_pitch in degrees (smoothness reference)")
      ->capture_default_str();
  ik->add_flag("--candidates", request.ik_candidates,
               "Show every branch and why the selection refused it");
}

}  // namespace
}  // namespace handpick::tools

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App cli{"Forward and inverse kinematics of the configured handpick arm",
               "handpick-kinematics"};
  tools::Request request;
  app::AddCommonFlags(cli, request.common);
  cli.add_flag("--json", request.json, "Print results as one JSON object per line");
  cli.fallthrough();  // before the subcommands, which inherit it: --json may follow them
  tools::AddSubcommands(cli, request);
  cli.require_subcommand(0, 1);
  return app::RunProgram(cli, argc, argv, request.common, [&]() -> int {
    const config::RobotConfig config = config::LoadRobotConfig(request.common.config_path());
    if (request.common.print_config) return app::PrintConfig(config);
    const kinematics::ArmModel arm = kinematics::ArmModel::FromConfig(config.arm());
    if (cli.got_subcommand("fk")) return tools::RunForward(arm, request);
    if (cli.got_subcommand("ik")) return tools::RunInverse(arm, request);
    throw std::invalid_argument("give a subcommand: fk or ik (see --help)");
  });
}
