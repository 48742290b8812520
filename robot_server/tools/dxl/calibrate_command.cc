#include "robot_server/tools/dxl/calibrate_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "robot_server/hardware/hardware_config_validation.h"
#include "robot_server/hardware/joint_servo_config.h"
#include "robot_server/tools/dxl/commands.h"
#include "robot_server/tools/dxl/joint_calibration.h"
#include "shared/app/program.h"

namespace handpick::dxl_tool {
namespace {

using hardware::Joint;
using hardware::kJointCount;
using Positions = std::array<std::int32_t, kJointCount>;

// One configured joint servo as found on the bus.
struct JointServo {
  Joint joint;
  int id;
  Found found;
};

// Every configured joint servo, answering with the configured model, torque switched off.
std::vector<JointServo> ReleaseJoints(Link& link, const config::ServoBusConfig& bus) {
  std::vector<JointServo> servos;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const Joint joint = static_cast<Joint>(i);
    const config::JointServoConfig& servo = hardware::JointServoConfigOf(bus, joint);
    const dxl::ServoModel* model = dxl::FindModel(servo.model());
    const int id = static_cast<int>(servo.id());
    const auto found = Probe(link, {model->protocol}, id);
    if (!found || found->model != model) {
      throw std::runtime_error(
          "servo_bus." + JointText(joint) + ": no " + std::string(model->display) +
          " answers at id " + std::to_string(id) + " at " + std::to_string(link.baud()) +
          " bit/s; run handpick-dxl setup (or fix servo_bus." + JointText(joint) + ".id/model)");
    }
    WriteChecked(link, *found, id, model->Get(dxl::Item::kTorqueEnable), 0);
    servos.push_back({joint, id, *found});
  }
  return servos;
}

Positions ReadPositions(Link& link, const std::vector<JointServo>& servos) {
  Positions positions{};
  for (const JointServo& servo : servos) {
    const dxl::ControlItem& item = servo.found.model->Get(dxl::Item::kPresentPosition);
    positions[static_cast<std::size_t>(servo.joint)] =
        static_cast<std::int32_t>(ReadChecked(link, servo.found, servo.id, item));
  }
  return positions;
}

// Every joint's calibration; std::runtime_error naming each joint that did not turn enough.
std::array<JointCalibration, kJointCount> CalibrateAll(const kinematics::ArmModel& arm,
                                                       const std::vector<JointServo>& servos,
                                                       const Positions& zero,
                                                       const Positions& check) {
  std::array<JointCalibration, kJointCount> result{};
  std::string problems;
  for (const JointServo& servo : servos) {
    const auto i = static_cast<std::size_t>(servo.joint);
    std::string problem;
    const auto joint = CalibrateJoint(*servo.found.model, arm.joint(static_cast<int>(i)),
                                      kCheckPoseDeg[i], {zero[i], check[i]}, &problem);
    if (joint)
      result[i] = *joint;
    else
      problems += "\n  " + JointText(servo.joint) + ": " + problem;
  }
  if (!problems.empty()) {
    throw std::runtime_error("calibration refused, nothing was written:" + problems);
  }
  return result;
}

// Refuses a calibration whose check pose lands the gripper too far from the marked one.
void CheckWithKinematics(const kinematics::ArmModel& arm,
                         const std::array<JointCalibration, kJointCount>& joints,
                         double tolerance_mm, Prompter& prompter) {
  std::array<double, kJointCount> measured{};
  std::string angles;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    measured[i] = joints[i].check_angle_deg;
    angles += "  " + JointText(static_cast<Joint>(i)) + " " +
              std::to_string(std::lround(measured[i])) + "° (marked " +
              std::to_string(std::lround(kCheckPoseDeg[i])) + "°)";
  }
  const double mismatch_mm = 1000 * CheckPoseMismatchM(arm, measured);
  prompter.Say("check pose measured:" + angles + "; gripper " + std::to_string(mismatch_mm) +
               " mm from the marked pose (fk)");
  if (mismatch_mm > tolerance_mm) {
    throw std::runtime_error(
        "calibration refused, nothing was written: the measured check pose "
        "puts the gripper " +
        std::to_string(mismatch_mm) + " mm from the marked one (tolerance " +
        std::to_string(tolerance_mm) + " mm); set both poses again, exactly at the marks");
  }
}

config::RobotConfig Calibrated(config::RobotConfig config, const Options& options,
                               const std::array<JointCalibration, kJointCount>& joints) {
  config::ServoBusConfig* bus = config.mutable_servo_bus();
  bus->set_backend("dynamixel");
  bus->set_device(options.device);
  bus->set_baud(options.baud);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    config::JointServoConfig* servo =
        hardware::MutableJointServoConfigOf(bus, static_cast<Joint>(i));
    servo->set_zero_offset_ticks(joints[i].zero_offset_ticks);
    servo->set_direction(joints[i].direction);
    servo->set_min_position_ticks(joints[i].min_position_ticks);
    servo->set_max_position_ticks(joints[i].max_position_ticks);
  }
  return config;
}

void WriteConfig(const std::string& path, const config::RobotConfig& config) {
  std::ofstream out(path, std::ios::trunc);
  out << "# Robot configuration written by handpick-dxl calibrate: servo_bus zero offsets,\n"
         "# directions and limits measured on the arm; load with robot_server --config.\n"
      << config::ToText(config);
  if (!out.flush()) throw std::runtime_error("cannot write " + path + "; check the directory");
  hardware::LoadCheckedRobotConfig(path);  // what robot_server will load: refuse it here first
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, GuidedOptions& guided) {
  auto* calibrate = app.add_subcommand(
      "calibrate",
      "Guided joint calibration with torque off. You set the arm in two poses when asked:\n"
      "  1. the " +
          ZeroPoseDescription() +
          ";\n"
          "  2. the " +
          CheckPoseDescription() +
          ".\n"
          "From the positions read in both, each joint's zero offset (pose 1), direction (which "
          "way\n"
          "it turned to pose 2) and tick limits (arm.<joint>.min_deg/max_deg) are derived, checked "
          "by\n"
          "forward kinematics (fk of the measured pose 2 against the marked one), and written "
          "with\n"
          "the rest of the configuration to --output for robot_server --config.");
  calibrate->add_option("--output,-o", guided.output, "Configuration file to write")->required();
  calibrate
      ->add_option("--tolerance-mm", guided.tolerance_mm,
                   "Largest accepted distance between the measured and the marked check "
                   "pose's gripper point, millimetres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

int Calibrate(const Options& options, const GuidedOptions& guided,
              const config::RobotConfig& config, Prompter& prompter) {
  if (std::filesystem::exists(guided.output) &&
      !prompter.Confirm(guided.output + " exists; replace it?")) {
    throw std::runtime_error("not replacing " + guided.output + "; nothing was written");
  }
  Link link(options, options.baud);
  const std::vector<JointServo> servos = ReleaseJoints(link, config.servo_bus());
  prompter.Say("Torque is OFF on all four joints: hold the arm, it can drop.");
  prompter.WaitForEnter("Move the arm to the " + ZeroPoseDescription() + ".");
  const Positions zero = ReadPositions(link, servos);
  prompter.WaitForEnter("Move the arm to the " + CheckPoseDescription() + ".");
  const Positions check = ReadPositions(link, servos);
  const auto arm = kinematics::ArmModel::FromConfig(config.arm());
  const auto joints = CalibrateAll(arm, servos, zero, check);
  CheckWithKinematics(arm, joints, guided.tolerance_mm, prompter);
  WriteConfig(guided.output, Calibrated(config, options, joints));
  nlohmann::json result = {{"output", guided.output}};
  std::string text = "wrote " + guided.output + " (robot_server --config " + guided.output + ")";
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const std::string joint = JointText(static_cast<Joint>(i));
    result[joint] = {{"zero_offset_ticks", joints[i].zero_offset_ticks},
                     {"direction", joints[i].direction},
                     {"min_position_ticks", joints[i].min_position_ticks},
                     {"max_position_ticks", joints[i].max_position_ticks}};
    text += "\n  " + joint + ": zero " + std::to_string(joints[i].zero_offset_ticks) +
            "  direction " + std::to_string(joints[i].direction) + "  limits " +
            std::to_string(joints[i].min_position_ticks) + " … " +
            std::to_string(joints[i].max_position_ticks) +
            (joints[i].limits_clamped ? " (the arm's range exceeds the servo's travel here)" : "");
  }
  Emit(options, result, text);
  return app::kExitOk;
}

}  // namespace handpick::dxl_tool
