// Fuzz target: a stream of incoming DDS samples (TargetPose, OperatorCommand, GestureEvent as
// raw CDR bytes) and control cycles, applied to the real robot controller through the same
// checks robot_server applies (wire version, sequence gates, target validation). Invariants:
// an accepted target is finite and inside the workspace; every joint goal and speed is finite
// and inside the joint limits, whatever the operator sent.
#include <cmath>
#include <optional>

#include "handpick_operator.h"
#include "robot_server/core/robot_controller.h"
#include "robot_server/server/wire_conversion.h"
#include "shared/config/config_loader.h"
#include "shared/dds/sequence_gate.h"
#include "shared/dds/wire_version.h"
#include "tests/fuzz/cdr_sample.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

namespace robot = handpick::robot;
using handpick::fuzz::FuzzInput;

// What one record of the input does.
enum class Record : std::uint8_t { kTarget, kCommand, kGesture, kCycle };

const handpick::config::RobotConfig& DefaultConfig() {
  static const auto config = handpick::config::LoadRobotConfig(std::nullopt);
  return config;
}

class Intake {
 public:
  Intake()
      : controller_(DefaultConfig(), handpick::dds::kWireVersion),
        workspace_(DefaultConfig().robot_id(), handpick::dds::kWireVersion,
                   DefaultConfig().workspace(), DefaultConfig().safety().max_target_age_ms()) {
    controller_.Start(robot::JointVector::Zero(), now_us_);
    for (auto& joint : feedback_) {  // a healthy servo: inside every supply and heat limit
      joint.voltage_v = 12;
      joint.temperature_c = 30;
    }
  }

  void Apply(Record record, FuzzInput& input) {
    if (record == Record::kCycle) return Cycle(1 + input.Take<std::uint8_t>() * 1000);
    const auto encoding = handpick::fuzz::TakeCdrEncoding(input);
    const auto bytes = input.TakeBytes(512);
    if (record == Record::kTarget) {
      handpick_TargetPose pose;
      if (DecodeCdr(bytes, encoding, handpick_TargetPose_desc, &pose)) OnTarget(pose);
    } else if (record == Record::kCommand) {
      handpick_OperatorCommand command;
      if (DecodeCdr(bytes, encoding, handpick_OperatorCommand_desc, &command)) OnCommand(command);
    } else {
      handpick_GestureEvent gesture;
      if (DecodeCdr(bytes, encoding, handpick_GestureEvent_desc, &gesture)) OnGesture(gesture);
    }
  }

 private:
  void OnTarget(const handpick_TargetPose& pose) {
    const robot::TargetSample sample = robot::ToTargetSample(pose);
    if (controller_.OnTarget(sample, now_us_) != robot::TargetVerdict::kAccept) return;
    HANDPICK_FUZZ_CHECK(sample.position_m.allFinite() && std::isfinite(sample.approach_pitch_rad) &&
                            std::isfinite(sample.wrist_twist_rad),
                        "an accepted target is finite");
    HANDPICK_FUZZ_CHECK(workspace_.InsideWorkspace(sample.position_m),
                        "an accepted target is inside the workspace");
  }

  // As robot_server's TakeCommands: version, then the station's sequence gate, then apply.
  void OnCommand(const handpick_OperatorCommand& command) {
    if (handpick::dds::CheckWireVersion(command) != handpick::dds::WireCheck::kMatch) return;
    if (!command_gate_.Admit(command).accepted()) return;
    if (const auto kind = robot::ToCommandKind(command.kind)) {
      controller_.OnCommand(*kind, command.speed_fraction, now_us_);
    }
  }

  void OnGesture(const handpick_GestureEvent& gesture) {
    if (handpick::dds::CheckWireVersion(gesture) != handpick::dds::WireCheck::kMatch) return;
    if (!gesture_gate_.Admit(gesture).accepted()) return;
    if (gesture.kind == handpick_GESTURE_HARVEST) controller_.OnHarvestGesture(now_us_);
  }

  // One control cycle `dt_us` later with servos that reach every goal (a perfect arm).
  void Cycle(std::int64_t dt_us) {
    now_us_ += dt_us;
    controller_.OnFeedback(feedback_, now_us_);
    const robot::ControlOutput& output =
        controller_.Tick(now_us_, static_cast<double>(dt_us) / 1e6);
    HANDPICK_FUZZ_CHECK(output.setpoint.allFinite() && output.speed_rad_s.allFinite(),
                        "joint goals and speeds are finite");
    HANDPICK_FUZZ_CHECK(controller_.arm().WithinJointLimits(output.setpoint),
                        "joint goals inside the joint limits");
    HANDPICK_FUZZ_CHECK(
        std::isfinite(output.tools.gripper_deg) && std::isfinite(output.tools.twist_deg),
        "tool goals are finite");
    for (int j = 0; j < robot::JointVector::RowsAtCompileTime; ++j) {
      feedback_[j].position_rad = output.setpoint[j];
      feedback_[j].goal_rad = output.setpoint[j];
    }
    robot::ControllerEvent event;
    while (controller_.PopEvent(&event)) {
    }
  }

  robot::RobotController controller_;
  robot::TargetValidator workspace_;  // only its workspace test is used
  handpick::dds::SequenceGate command_gate_;
  handpick::dds::SequenceGate gesture_gate_;
  handpick::hardware::JointFeedbacks feedback_{};
  std::int64_t now_us_ = 1'000'000;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput input({data, size});
  Intake intake;
  for (int records = 0; !input.empty() && records < 256; ++records) {
    intake.Apply(static_cast<Record>(input.TakeIndex(4)), input);
  }
  return 0;
}
