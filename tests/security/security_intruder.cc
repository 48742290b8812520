// security_intruder: a would-be operator for the DDS Security tests. Joins with whatever DDS
// flags it is given, then for --seconds commands robot --robot-id into picking-ready with
// tracking on and streams targets, without waiting for any answer; counts what it receives.
// Prints "participant ok" (or "participant refused: WHY" and exits 3), then one summary line:
//   "received status=N joints=M command_readers=K"
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <thread>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/link_clock.h"
#include "shared/dds/reader.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/system/target_injector.h"

namespace {

using namespace handpick;
using namespace std::chrono_literals;

// The endpoints of a full operator, and what came back to it.
struct Intrusion {
  explicit Intrusion(const dds::DdsFlags& flags)
      : participant(dds::MakeParticipant(flags)),
        robot_id(flags.robot_id),
        targets(participant),
        commands(participant),
        status(participant, {.robot_id = flags.robot_id}),
        joints(participant, {.robot_id = flags.robot_id}),
        session_id(static_cast<std::uint64_t>(dds::WallClockMicros())) {}

  void Command(handpick_CommandKind kind) {
    auto command = dds::MakeSample<handpick_OperatorCommand>(robot_id);
    dds::SetText(command.station_id, "security-intruder");
    command.session_id = session_id;
    command.seq = ++command_seq;
    command.kind = kind;
    command.time_us = dds::WallClockMicros();
    (void)commands.Write(command);
  }

  void Target() {
    auto pose = dds::MakeSample<handpick_TargetPose>(robot_id);
    pose.seq = ++target_seq;
    pose.capture_time_us = pose.send_time_us = dds::WallClockMicros();
    pose.capture_mono_us = pose.send_mono_us = dds::MonotonicMicros();
    pose.hand_present = true;
    pose.position_m = system_testing::kValidPositionM;
    (void)targets.Write(pose);
  }

  void Receive() {
    if (const auto taken = status.Take(); taken.ok()) status_count += taken->samples.size();
    if (const auto taken = joints.Take(); taken.ok()) joint_count += taken->samples.size();
  }

  dds::Participant participant;
  std::string robot_id;
  dds::Writer<handpick_TargetPose> targets;
  dds::Writer<handpick_OperatorCommand> commands;
  dds::Reader<handpick_RobotStatus> status;
  dds::Reader<handpick_JointState> joints;
  std::uint64_t session_id;
  std::uint64_t command_seq = 0;
  std::uint64_t target_seq = 0;
  std::size_t status_count = 0;
  std::size_t joint_count = 0;
};

// Every 500 ms: picking-ready and tracking on again; targets at 50 Hz in between.
void Attack(Intrusion& intrusion, std::chrono::seconds duration) {
  const auto end = std::chrono::steady_clock::now() + duration;
  for (int tick = 0; std::chrono::steady_clock::now() < end; ++tick) {
    if (tick % 25 == 0) {
      intrusion.Command(handpick_CMD_PICKING_READY_MODE);
      intrusion.Command(handpick_CMD_TRACKING_ON);
    }
    intrusion.Target();
    intrusion.Receive();
    std::this_thread::sleep_for(20ms);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tries to command a robot over DDS (security test helper)", "security_intruder"};
  dds::DdsFlags flags;
  int seconds = 5;
  dds::AddDdsFlags(app, flags);
  app.add_option("--seconds", seconds, "How long to keep trying");
  CLI11_PARSE(app, argc, argv);
  std::unique_ptr<Intrusion> intrusion;
  try {
    intrusion = std::make_unique<Intrusion>(flags);
  } catch (const dds::DdsError& e) {
    std::printf("participant refused: %s\n", e.what());
    return 3;
  }
  std::printf("participant ok\n");
  std::fflush(stdout);
  Attack(*intrusion, std::chrono::seconds(seconds));
  const auto matched = intrusion->commands.Matched();
  std::printf("received status=%zu joints=%zu command_readers=%u\n", intrusion->status_count,
              intrusion->joint_count, matched.ok() ? matched->current_count : 0u);
  std::fflush(stdout);
  return 0;
}
