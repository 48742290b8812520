#include "robot_server/server/wire_conversion.h"

#include <cstring>

#include "shared/dds/text_field.h"

namespace handpick::robot {
namespace {

void SetCheck(handpick_SelfCheckItem* item, const char* name, CheckResult result,
              const char* detail) {
  dds::SetText(item->name, name);
  item->result = result == CheckResult::kPass      ? handpick_CHECK_PASSED
                 : result == CheckResult::kFail    ? handpick_CHECK_FAILED
                 : result == CheckResult::kRunning ? handpick_CHECK_RUNNING
                                                   : handpick_CHECK_NOT_RUN;
  dds::SetText(item->detail, detail);
}

}  // namespace

TargetSample ToTargetSample(const handpick_TargetPose& pose) {
  TargetSample sample;
  sample.robot_id = dds::TextOf(pose.robot_id);
  sample.wire_version = pose.wire_version;
  sample.session_id = pose.session_id;
  sample.sequence = pose.seq;
  sample.source_time_us = pose.source_time_us;
  sample.capture_time_us = pose.capture_time_us;
  sample.send_time_us = pose.send_time_us;
  sample.hand_frame_id = pose.hand_frame_id;
  sample.capture_mono_us = pose.capture_mono_us;
  sample.send_mono_us = pose.send_mono_us;
  sample.echo_robot_mono_us = pose.echo_robot_mono_us;
  sample.echo_receive_mono_us = pose.echo_receive_mono_us;
  sample.position_m = {pose.position_m.x, pose.position_m.y, pose.position_m.z};
  sample.approach_pitch_rad = pose.approach_pitch_rad;
  sample.wrist_twist_rad = pose.wrist_twist_rad;
  sample.hand_present = pose.hand_present;
  return sample;
}

std::optional<CommandKind> ToCommandKind(handpick_CommandKind kind) {
  switch (kind) {
    case handpick_CMD_ZERO_MODE: return CommandKind::kZeroMode;
    case handpick_CMD_PICKING_READY_MODE: return CommandKind::kPickingReadyMode;
    case handpick_CMD_DROP_MODE: return CommandKind::kDropMode;
    case handpick_CMD_TRACKING_ON: return CommandKind::kTrackingOn;
    case handpick_CMD_TRACKING_OFF: return CommandKind::kTrackingOff;
    case handpick_CMD_PICK: return CommandKind::kPick;
    case handpick_CMD_SET_SPEED: return CommandKind::kSetSpeed;
    case handpick_CMD_EMERGENCY_STOP: return CommandKind::kEmergencyStop;
    case handpick_CMD_FAULT_RESET: return CommandKind::kFaultReset;
    case handpick_CMD_SELF_CHECK: return CommandKind::kSelfCheck;
    case handpick_CMD_REARM: return CommandKind::kReArm;
    case handpick_CMD_CONFIRM_YES:
      return CommandKind::kConfirmYes;
    case handpick_CMD_CONFIRM_NO:
      return CommandKind::kConfirmNo;
    case handpick_CMD_SET_HARVEST_GESTURE: return std::nullopt;  // the node keeps it
  }
  return std::nullopt;
}

handpick_RobotMode ToWire(RobotMode mode) {
  switch (mode) {
    case RobotMode::kIdle: return handpick_MODE_IDLE;
    case RobotMode::kZero: return handpick_MODE_ZERO;
    case RobotMode::kPickingReady: return handpick_MODE_PICKING_READY;
    case RobotMode::kFruitDropping: return handpick_MODE_DROP;
    case RobotMode::kPicking: return handpick_MODE_HARVESTING;
    case RobotMode::kSafeStop: return handpick_MODE_SAFE_STOP;
    case RobotMode::kEmergencyStop: return handpick_MODE_EMERGENCY_STOP;
  }
  return handpick_MODE_IDLE;
}

handpick_HarvestPhase ToWire(HarvestPhase phase) {
  switch (phase) {
    case HarvestPhase::kIdle: return handpick_PHASE_IDLE;
    case HarvestPhase::kGrip: return handpick_PHASE_GRIP;
    case HarvestPhase::kCut: return handpick_PHASE_CUT;
    case HarvestPhase::kTwist: return handpick_PHASE_TWIST;
    case HarvestPhase::kRetreat: return handpick_PHASE_RETREAT;
    case HarvestPhase::kToBasket: return handpick_PHASE_MOVE_TO_BASKET;
    case HarvestPhase::kRelease: return handpick_PHASE_RELEASE;
    case HarvestPhase::kReturn: return handpick_PHASE_RETURN;
  }
  return handpick_PHASE_IDLE;
}

handpick_FaultCode ToWire(FaultCode code) {
  switch (code) {
    case FaultCode::kNone: return handpick_FAULT_NONE;
    case FaultCode::kBadTarget: return handpick_FAULT_BAD_TARGET;
    case FaultCode::kUnreachableTarget: return handpick_FAULT_TARGET_UNREACHABLE;
    case FaultCode::kOperatorLost: return handpick_FAULT_OPERATOR_LINK_LOST;
    case FaultCode::kServoTimeout: return handpick_FAULT_SERVO_TIMEOUT;
    case FaultCode::kServoCorrupt: return handpick_FAULT_SERVO_CORRUPT;
    case FaultCode::kServoOverload: return handpick_FAULT_SERVO_OVERLOAD;
    case FaultCode::kServoOverheat: return handpick_FAULT_SERVO_OVER_TEMPERATURE;
    case FaultCode::kServoVoltage: return handpick_FAULT_SERVO_VOLTAGE;
    case FaultCode::kServoError: return handpick_FAULT_SERVO_ERROR;
    case FaultCode::kToolFault: return handpick_FAULT_TOOL;
    case FaultCode::kEmergencyStop: return handpick_FAULT_EMERGENCY_STOP;
    case FaultCode::kCommandRefused: return handpick_FAULT_COMMAND_REFUSED;
    case FaultCode::kPickAborted: return handpick_FAULT_PICK_ABORTED;
    case FaultCode::kSelfCheckFailed:
      return handpick_FAULT_SELF_CHECK_FAILED;
  }
  return handpick_FAULT_INTERNAL;
}

handpick_FaultSeverity ToWire(FaultSeverity severity) {
  switch (severity) {
    case FaultSeverity::kInfo: return handpick_SEVERITY_INFO;
    case FaultSeverity::kWarning: return handpick_SEVERITY_WARNING;
    case FaultSeverity::kError: return handpick_SEVERITY_ERROR;
    case FaultSeverity::kCritical: return handpick_SEVERITY_CRITICAL;
  }
  return handpick_SEVERITY_CRITICAL;
}

handpick_LinkState ToWire(LinkState link) {
  switch (link) {
    case LinkState::kNever: return handpick_LINK_NEVER;
    case LinkState::kOk: return handpick_LINK_OK;
    case LinkState::kLost: return handpick_LINK_LOST;
    case LinkState::kTimedOut: return handpick_LINK_TIMED_OUT;
  }
  return handpick_LINK_LOST;
}

void FillJointState(const JointStateInputs& in, handpick_JointState* out) {
  for (int j = 0; j < static_cast<int>(hardware::kJointCount); ++j) {
    const hardware::JointFeedback& f = (*in.feedback)[j];
    handpick_ServoState& s = out->joints[j];
    s.position_rad = f.position_rad;
    s.velocity_rad_s = f.velocity_rad_s;
    s.load_fraction = f.load;
    s.temperature_c = f.temperature_c;
    s.voltage_v = f.voltage_v;
    s.goal_rad = in.output->setpoint[j];
    s.error_flags = f.error_bits;
    s.stale = f.stale;
  }
  out->tools[0].goal_rad = kinematics::DegToRad(in.output->tools.twist_deg);
  out->tools[1].goal_rad = kinematics::DegToRad(in.output->tools.gripper_deg);
  out->cutter_on = in.output->tools.cutter_on;
  out->applied_target_seq = in.applied_target_seq;
  out->applied_target_capture_time_us = in.applied_target_capture_time_us;
  out->goal_write_time_us = in.goal_write_time_us;
  out->applied_target_capture_mono_us = in.applied_target_capture_mono_us;
  out->goal_write_mono_us = in.goal_write_mono_us;
  out->applied_target_latency_us = in.latency_us;
  out->latency_uncertainty_us = in.latency_uncertainty_us;
}

void FillStatus(const ControllerStatus& status, handpick_GestureKind harvest_gesture,
                std::uint64_t last_command_seq, handpick_RobotStatus* out) {
  out->mode = ToWire(status.mode);
  out->harvest_phase = ToWire(status.phase);
  out->last_fault = ToWire(status.last_fault);
  out->fruit_count = status.fruits_picked;
  out->picks_aborted = status.picks_aborted;
  out->last_pick_duration_us = static_cast<std::int64_t>(status.last_pick_duration_s * 1e6);
  out->operator_link = ToWire(status.safety.link);
  out->estop_latched = status.safety.estop_latched;
  out->fault_latched = status.safety.fault_latched;
  out->rearm_required = status.safety.rearm_required;
  out->tracking_on = status.tracking;
  out->arm_moving = status.arm_moving;
  out->speed_fraction = status.speed_scale;
  out->harvest_gesture = harvest_gesture;
  out->last_command_seq = last_command_seq;
  out->targets_rejected = status.targets_rejected;
  out->targets_late = status.targets_late;
  const SelfCheck& check = status.self_check;
  SetCheck(&out->self_check[0], "communication", check.communication, "every servo answers");
  SetCheck(&out->self_check[1], "hand_source", check.hand_source, "operator samples arrive");
  SetCheck(&out->self_check[2], "workspace", check.workspace, "workspace corners reachable");
  SetCheck(&out->self_check[3], "joint_motion", check.joint_motion,
           "each joint steps out and back");
  for (int j = 0; j < kinematics::kJointCount; ++j) {
    const JointCheckResult& joint = check.joints[j];
    char detail[64];
    DescribeJointMeasurement(joint, detail, sizeof detail);
    SetCheck(&out->self_check[4 + j], kinematics::JointName(j), CheckResultOf(joint.verdict),
             detail);
  }
  out->self_check_count = 8;
}

void FillFault(const ControllerEvent& event, std::uint64_t seq, handpick_Fault* out) {
  out->seq = seq;
  out->code = ToWire(event.code);
  out->severity = ToWire(event.severity);
  out->active = true;
  out->joint_index = event.joint;
  dds::SetText(out->text, event.message());
}

void FillHarvestEvent(const ControllerEvent& event, handpick_HarvestEvent* out) {
  out->pick_number = event.pick_number;
  out->phase = handpick_PHASE_IDLE;
  out->outcome = event.kind == EventKind::kPickStarted     ? handpick_OUTCOME_STARTED
                 : event.kind == EventKind::kPickCompleted ? handpick_OUTCOME_COMPLETED
                                                           : handpick_OUTCOME_ABORTED;
  out->duration_us = static_cast<std::int64_t>(event.duration_s * 1e6);
  dds::SetText(out->reason, event.message());
}

}  // namespace handpick::robot
