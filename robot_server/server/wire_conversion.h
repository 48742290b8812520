// Translation between the DDS wire contract (idl/) and the robot controller's own types.
// Pure functions with no allocation, so the node's loop can call them every cycle.
#pragma once

#include <optional>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "robot_server/core/robot_controller.h"

namespace handpick::robot {

// The intake view of a received target (the robot id points into `pose`).
TargetSample ToTargetSample(const handpick_TargetPose& pose);

// The controller command of a wire command; empty for kinds the robot does not act on.
std::optional<CommandKind> ToCommandKind(handpick_CommandKind kind);

handpick_RobotMode ToWire(RobotMode mode);
handpick_HarvestPhase ToWire(HarvestPhase phase);
handpick_FaultCode ToWire(FaultCode code);
handpick_FaultSeverity ToWire(FaultSeverity severity);
handpick_LinkState ToWire(LinkState link);

// Joint telemetry: feedback of the arm joints, the tool state and the target behind the goals.
struct JointStateInputs {
  const hardware::JointFeedbacks* feedback = nullptr;
  const ControlOutput* output = nullptr;
  std::uint64_t applied_target_seq = 0;
  std::int64_t applied_target_capture_time_us = 0;
  std::int64_t goal_write_time_us = 0;
  std::int64_t applied_target_capture_mono_us = 0;  // the station's clock
  std::int64_t goal_write_mono_us = 0;              // the robot's clock
  std::int64_t latency_us = -1;                     // hand frame -> goals, -1 unknown
  std::int64_t latency_uncertainty_us = 0;
};
void FillJointState(const JointStateInputs& in, handpick_JointState* out);

// The status sample of the controller's state (robot id and wire version already set).
void FillStatus(const ControllerStatus& status, handpick_GestureKind harvest_gesture,
                std::uint64_t last_command_seq, handpick_RobotStatus* out);

// A fault sample of a controller event of kind kFault.
void FillFault(const ControllerEvent& event, std::uint64_t seq, handpick_Fault* out);

// A harvest sample of a pick event.
void FillHarvestEvent(const ControllerEvent& event, handpick_HarvestEvent* out);

}  // namespace handpick::robot
