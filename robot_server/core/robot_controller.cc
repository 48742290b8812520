#include "robot_server/core/robot_controller.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "shared/config/config_loader.h"

namespace handpick::robot {
namespace {

using kinematics::DegToRad;
using kinematics::RadToDeg;

// Below this setpoint speed on every joint the arm counts as standing still.
constexpr double kMovingRadPerS = 1e-3;
// A pick asked for while the arm still moves toward the hand waits this long for it to arrive.
constexpr std::int64_t kPickArrivalWaitUs = 3'000'000;
// A fruit is 5-8 cm across: a gripper come to rest within 3 cm of where it was going when the
// pick was asked for is at that fruit, whatever the hand's drift meanwhile.
constexpr double kSameFruitM = 0.03;

JointVector PoseToJoints(const config::JointPoseDeg& pose) {
  return JointVector(DegToRad(pose.waist()), DegToRad(pose.shoulder()), DegToRad(pose.elbow()),
                     DegToRad(pose.wrist_pitch()));
}

Eigen::Vector3d PointToVector(const config::PointM& p) { return {p.x_m(), p.y_m(), p.z_m()}; }

AbortReason AbortReasonFor(RobotMode mode) {
  return mode == RobotMode::kEmergencyStop ? AbortReason::kEmergencyStop : AbortReason::kServoFault;
}

}  // namespace

CheckResult CheckResultOf(JointCheckVerdict verdict) {
  if (verdict == JointCheckVerdict::kNotRun) return CheckResult::kNotRun;
  if (verdict == JointCheckVerdict::kRunning || verdict == JointCheckVerdict::kAwaitingAnswer) {
    return CheckResult::kRunning;
  }
  return IsPass(verdict) ? CheckResult::kPass : CheckResult::kFail;
}

std::string_view RobotModeName(RobotMode mode) {
  switch (mode) {
    case RobotMode::kIdle:
      return "idle";
    case RobotMode::kZero:
      return "zero";
    case RobotMode::kPickingReady:
      return "picking-ready";
    case RobotMode::kFruitDropping:
      return "fruit-dropping";
    case RobotMode::kPicking:
      return "picking";
    case RobotMode::kSafeStop:
      return "safe-stop";
    case RobotMode::kEmergencyStop:
      return "emergency-stop";
  }
  return "unknown";
}

std::string_view CommandKindName(CommandKind kind) {
  switch (kind) {
    case CommandKind::kZeroMode:
      return "zero";
    case CommandKind::kPickingReadyMode:
      return "ready";
    case CommandKind::kDropMode:
      return "drop";
    case CommandKind::kTrackingOn:
      return "tracking-on";
    case CommandKind::kTrackingOff:
      return "tracking-off";
    case CommandKind::kPick:
      return "pick";
    case CommandKind::kSetSpeed:
      return "speed";
    case CommandKind::kEmergencyStop:
      return "e-stop";
    case CommandKind::kFaultReset:
      return "fault-reset";
    case CommandKind::kReArm:
      return "re-arm";
    case CommandKind::kSelfCheck:
      return "self-check";
    case CommandKind::kConfirmYes:
      return "yes";
    case CommandKind::kConfirmNo:
      return "no";
  }
  return "unknown";
}

RobotController::RobotController(const config::RobotConfig& config, std::uint32_t wire_version)
    : config_(config),
      ik_(kinematics::ArmModel::FromConfig(config.arm())),
      validator_(config.robot_id(), wire_version, config.workspace(),
                 config.safety().max_target_age_ms()),
      safety_(config.safety()),
      feedback_monitor_(config.safety()),
      limiter_(MotionLimiter::FromConfig(config.motion())),
      sequencer_(config.harvest()),
      joint_check_(
          config.self_check(), ik_.model(),
          hardware::GravityLoadModel(config.servo_bus(), hardware::GeometryOf(config.arm())),
          limiter_.max_speeds()) {
  const kinematics::IkResult ready =
      ik_.Solve(PointToVector(config.harvest().ready_position()), JointVector::Zero());
  if (!ready.ok()) {
    throw config::ConfigError(
        {{"<robot config>", 0, 0, "harvest.ready_position",
          std::string("the arm cannot reach it: ") + kinematics::StatusMessage(ready.status)}});
  }
  ready_joints_ = ready.joints_rad();
  basket_joints_ = CheckedPose(config.harvest().basket_pose(), "harvest.basket_pose.");
  zero_joints_ = CheckedPose(config.harvest().zero_pose(), "harvest.zero_pose.");
  status_.speed_scale = config.motion().default_speed_scale();
}

JointVector RobotController::CheckedPose(const config::JointPoseDeg& pose,
                                         const char* field_prefix) const {
  const JointVector joints = PoseToJoints(pose);
  int joint = -1;
  if (!ik_.model().WithinJointLimits(joints, &joint)) {
    throw config::ConfigError(
        {{"<robot config>", 0, 0, std::string(field_prefix) + kinematics::JointName(joint),
          "outside that joint's limits in arm { }"}});
  }
  return joints;
}

void RobotController::Start(const JointVector& measured, std::int64_t now_us) {
  limiter_.Reset(measured);
  measured_ = measured;
  status_.mode = RobotMode::kIdle;
  output_.setpoint = measured;
  output_.tools = sequencer_.RestTools();
  previous_link_ = safety_.Evaluate(now_us).link;
}

TargetVerdict RobotController::OnTarget(const TargetSample& sample, std::int64_t now_us) {
  const TargetVerdict verdict = validator_.Check(sample);
  if (verdict == TargetVerdict::kWrongRobot) return verdict;
  if (IsFaultVerdict(verdict)) {
    ++status_.targets_rejected;
    if (verdict == TargetVerdict::kLate) ++status_.targets_late;
    // Rate-limited: the first, then one report per 256 refusals.
    if (status_.targets_rejected == 1 || (status_.targets_rejected & 0xFF) == 0) {
      char age[48] = "";
      if (verdict == TargetVerdict::kLate) {
        std::snprintf(age, sizeof age, ", %.0f ms old", static_cast<double>(sample.age_us) / 1e3);
      }
      events_.Push({EventKind::kFault, FaultCode::kBadTarget, FaultSeverity::kWarning},
                   "target %llu refused: %.*s%s (%llu refused so far, %llu late)",
                   static_cast<unsigned long long>(sample.sequence),
                   static_cast<int>(TargetVerdictName(verdict).size()),
                   TargetVerdictName(verdict).data(), age,
                   static_cast<unsigned long long>(status_.targets_rejected),
                   static_cast<unsigned long long>(status_.targets_late));
    }
    status_.last_fault = FaultCode::kBadTarget;
    return verdict;
  }
  safety_.OnOperatorSample(now_us);
  if (verdict == TargetVerdict::kNoHand) {
    status_.has_target = false;  // the hand is gone: hold, never chase its last position
    if (status_.tracking) engage_ = Engage::kPending;  // it may come back far from the arm
    return verdict;
  }
  status_.last_target_sequence = sample.sequence;
  status_.last_target_source_time_us = sample.source_time_us;
  const SafetyDecision decision = safety_.Evaluate(now_us);
  if (status_.mode != RobotMode::kPickingReady || !status_.tracking || !decision.tracking_allowed) {
    return verdict;
  }
  // The arm's configured approach is the reference: the station does not know the gripper, and
  // sends an offset from it (0 = the configured approach, as the ready pose and self-check use).
  const double pitch_rad = arm().default_approach_pitch_rad() + sample.approach_pitch_rad;
  const kinematics::IkResult ik =
      ik_.Solve(kinematics::IkTarget{sample.position_m, pitch_rad}, limiter_.position());
  if (ik.ok()) {
    tracking_goal_ = ik.joints_rad();
    status_.has_target = true;
    if (engage_ == Engage::kPending) EngageFirstTarget(now_us);
  } else if (target_reachable_) {
    events_.Push({EventKind::kFault, FaultCode::kUnreachableTarget, FaultSeverity::kWarning},
                 "target %.3f %.3f %.3f m not reachable (%s); holding the last reachable one",
                 sample.position_m.x(), sample.position_m.y(), sample.position_m.z(),
                 kinematics::StatusToken(ik.status));
  }
  target_reachable_ = ik.ok();
  return verdict;
}

CommandResult RobotController::Refuse(CommandKind kind, std::string_view reason,
                                      std::int64_t now_us) {
  ControllerEvent event{EventKind::kFault, FaultCode::kCommandRefused, FaultSeverity::kInfo};
  event.time_us = now_us;
  events_.Push(event, "command %.*s refused: %.*s", static_cast<int>(CommandKindName(kind).size()),
               CommandKindName(kind).data(), static_cast<int>(reason.size()), reason.data());
  return {false, reason};
}

CommandResult RobotController::SetMode(RobotMode mode, std::int64_t) {
  status_.mode = mode;
  pick_requested_until_us_ = 0;
  status_.tracking = false;
  status_.has_target = false;
  return {true, {}};
}

CommandResult RobotController::OnCommand(CommandKind kind, double value, std::int64_t now_us) {
  const RobotMode mode = status_.mode;
  if (kind == CommandKind::kEmergencyStop) {
    safety_.OnEmergencyStop();
    StopArm(RobotMode::kEmergencyStop, FaultCode::kEmergencyStop, -1, "emergency stop", now_us);
    return {true, {}};
  }
  if (kind == CommandKind::kFaultReset) {
    if (!safety_.OnFaultReset(now_us)) {
      return Refuse(kind, "the operator link must be up to reset faults", now_us);
    }
    feedback_monitor_.Reset();
    if (mode == RobotMode::kEmergencyStop || mode == RobotMode::kSafeStop) {
      return SetMode(RobotMode::kIdle, now_us);
    }
    return {true, {}};
  }
  if (kind == CommandKind::kSelfCheck) return StartSelfCheck(now_us);
  if (kind == CommandKind::kConfirmYes || kind == CommandKind::kConfirmNo) {
    if (!joint_check_.Answer(kind == CommandKind::kConfirmYes)) {
      return Refuse(kind, "no self-check question is waiting for an answer", now_us);
    }
    return {true, {}};
  }
  if (mode == RobotMode::kEmergencyStop || mode == RobotMode::kSafeStop) {
    return Refuse(kind, "the arm is stopped; send fault-reset first", now_us);
  }
  if (mode == RobotMode::kPicking) {
    return Refuse(kind, "a pick is running; only emergency stop interrupts it", now_us);
  }
  if (joint_check_.active() && kind != CommandKind::kSetSpeed) {
    return Refuse(kind, "the self-check is moving the arm; wait for its result or e-stop", now_us);
  }
  switch (kind) {
    case CommandKind::kZeroMode:
      return SetMode(RobotMode::kZero, now_us);
    case CommandKind::kPickingReadyMode:
      return SetMode(RobotMode::kPickingReady, now_us);
    case CommandKind::kDropMode:
      return SetMode(RobotMode::kFruitDropping, now_us);
    case CommandKind::kTrackingOn:
      if (mode != RobotMode::kPickingReady) {
        return Refuse(kind, "tracking needs picking-ready mode", now_us);
      }
      if (!safety_.OnReArm(now_us)) return Refuse(kind, "no operator stream yet", now_us);
      if (config_.self_check().before_tracking() && !joint_check_passed_) {
        const CommandResult check = StartSelfCheck(now_us);
        return Refuse(kind,
                      check.applied ? "the self-check runs first (self_check.before_tracking); "
                                      "tracking on again once it passed"
                                    : "the self-check must pass first "
                                      "(self_check.before_tracking) and cannot run now",
                      now_us);
      }
      status_.tracking = true;
      status_.has_target = false;
      engage_ = Engage::kPending;
      return {true, {}};
    case CommandKind::kTrackingOff:
      status_.tracking = false;
      status_.has_target = false;
      return {true, {}};
    case CommandKind::kPick:
      return RequestPick(now_us);
    case CommandKind::kSetSpeed:
      if (!(value > 0 && value <= 1)) return Refuse(kind, "speed must be in (0, 1]", now_us);
      status_.speed_scale = value;
      return {true, {}};
    case CommandKind::kReArm:
      if (!safety_.OnReArm(now_us)) return Refuse(kind, "the operator link is not up", now_us);
      status_.has_target = false;
      engage_ = Engage::kPending;
      return {true, {}};
    default:
      return Refuse(kind, "not handled", now_us);
  }
}

CommandResult RobotController::OnHarvestGesture(std::int64_t now_us) {
  return OnCommand(CommandKind::kPick, 0, now_us);
}

std::string_view RobotController::PickBlocker(std::int64_t now_us) {
  if (status_.mode != RobotMode::kPickingReady) return "picking needs picking-ready mode";
  const SafetyDecision safety = safety_.Evaluate(now_us);
  if (safety.link != LinkState::kOk || safety.rearm_required) {
    return "the operator link was lost; re-arm first";
  }
  return {};
}

// The gripper must be at the fruit the operator chose, so a pick asked for while the arm still
// catches up with the hand starts when it arrives.
CommandResult RobotController::RequestPick(std::int64_t now_us) {
  if (const std::string_view blocker = PickBlocker(now_us); !blocker.empty()) {
    return Refuse(CommandKind::kPick, blocker, now_us);
  }
  pick_requested_until_us_ = now_us + kPickArrivalWaitUs;
  const bool following = status_.tracking && status_.has_target;
  requested_pick_point_m_ =
      ik_.model().ForwardPose(following ? tracking_goal_ : limiter_.position()).position_m;
  return {true, {}};
}

void RobotController::StartRequestedPick(std::int64_t now_us) {
  const bool waiting = now_us <= pick_requested_until_us_;
  if (limiter_.velocity().cwiseAbs().maxCoeff() > kMovingRadPerS) {
    if (waiting) return;
    pick_requested_until_us_ = 0;
    Refuse(CommandKind::kPick, "the arm did not come to rest at the hand's target; tap again",
           now_us);
    return;
  }
  // At rest, but not where it was going when the operator tapped: paused on the way while the
  // hand still points there, it waits on; where the hand moved on before the arm (approaching
  // slowly after a jump, say) reached that fruit, the pick would cut at one nobody chose.
  const auto gripper_at = [this](const JointVector& joints) {
    return ik_.model().ForwardPose(joints).position_m;
  };
  const Eigen::Vector3d& asked = requested_pick_point_m_;
  if ((gripper_at(limiter_.position()) - asked).norm() > kSameFruitM) {
    const bool hand_still_there = (gripper_at(tracking_goal_) - asked).norm() <= kSameFruitM;
    if (waiting && hand_still_there) return;
    pick_requested_until_us_ = 0;
    Refuse(CommandKind::kPick,
           "the hand moved on before the arm reached where it tapped; tap again at the fruit",
           now_us);
    return;
  }
  pick_requested_until_us_ = 0;
  StartPick(now_us);
}

CommandResult RobotController::StartPick(std::int64_t now_us) {
  if (const std::string_view blocker = PickBlocker(now_us); !blocker.empty()) {
    return Refuse(CommandKind::kPick, blocker, now_us);
  }
  PickPlan plan;
  plan.start = limiter_.position();
  const kinematics::ArmPose pose = ik_.model().ForwardPose(plan.start);
  const Eigen::Vector2d radial = pose.position_m.head<2>().normalized();
  Eigen::Vector3d retreat_point = pose.position_m;
  retreat_point.head<2>() -= config_.harvest().retreat_m() * radial;
  const kinematics::IkResult retreat =
      ik_.Solve(kinematics::IkTarget{retreat_point, pose.approach_pitch_rad}, plan.start);
  if (!retreat.ok()) {
    return Refuse(CommandKind::kPick, "the gripper cannot back off from here; move out a little",
                  now_us);
  }
  plan.retreat = retreat.joints_rad();
  plan.basket = basket_joints_;
  sequencer_.Start(plan, now_us);
  pick_goal_ = plan.start;
  status_.mode = RobotMode::kPicking;
  status_.has_target = false;
  ++pick_number_;
  status_.pick_number = pick_number_;
  ControllerEvent event{EventKind::kPickStarted, FaultCode::kNone, FaultSeverity::kInfo};
  event.pick_number = pick_number_;
  event.time_us = now_us;
  events_.Push(event, "pick %u started at %.3f %.3f %.3f m", pick_number_, pose.position_m.x(),
               pose.position_m.y(), pose.position_m.z());
  return {true, {}};
}

void RobotController::StopArm(RobotMode mode, FaultCode code, int joint, std::string_view what,
                              std::int64_t now_us) {
  AbortJointCheck(what, now_us);
  if (sequencer_.active()) {
    EndPick(sequencer_.Abort(AbortReasonFor(mode), limiter_.position(), now_us), now_us);
  }
  status_.mode = mode;
  pick_requested_until_us_ = 0;
  status_.tracking = false;
  status_.has_target = false;
  status_.last_fault = code;
  ControllerEvent event{EventKind::kFault, code, FaultSeverity::kCritical};
  event.joint = static_cast<std::int8_t>(joint);
  event.time_us = now_us;
  const char* joint_name = joint >= 0 ? kinematics::JointName(joint) : "arm";
  events_.Push(event, "%s: %.*s; arm stopped, send fault-reset when cleared", joint_name,
               static_cast<int>(what.size()), what.data());
}

void RobotController::OnFeedback(const hardware::JointFeedbacks& feedback, std::int64_t now_us) {
  feedback_ok_ = true;
  for (int j = 0; j < kinematics::kJointCount; ++j) {
    measured_[j] = feedback[j].position_rad;
    measured_load_[j] = feedback[j].load;
    feedback_ok_ = feedback_ok_ && !feedback[j].faulted && !feedback[j].stale;
  }
  FeedbackMonitor::Verdicts verdicts;
  const int count = feedback_monitor_.Check(feedback, now_us, &verdicts);
  for (int i = 0; i < count; ++i) {
    if (!verdicts[i].stop) {
      ReportToleratedCorruption(verdicts[i], feedback[verdicts[i].joint], now_us);
      continue;
    }
    safety_.OnServoFault();
    StopArm(RobotMode::kSafeStop, verdicts[i].code, verdicts[i].joint,
            DescribeServoFault(verdicts[i], feedback[verdicts[i].joint]), now_us);
  }
}

std::string_view RobotController::DescribeServoFault(const FeedbackVerdict& verdict,
                                                     const hardware::JointFeedback& joint) {
  const std::string_view name = FaultCodeName(verdict.code);
  char* text = fault_text_.data();
  if (verdict.code == FaultCode::kServoCorrupt) {
    std::snprintf(text, fault_text_.size(), "no good reply for %.0f ms, %llu corrupt",
                  verdict.value, static_cast<unsigned long long>(joint.corrupt_replies));
  } else if (verdict.code == FaultCode::kServoTimeout) {
    std::snprintf(text, fault_text_.size(), "servo silent, %.0f replies lost in a row",
                  verdict.value);
  } else if (verdict.code == FaultCode::kServoOverheat) {
    std::snprintf(text, fault_text_.size(), "servo overheat, %.0f degC", verdict.value);
  } else if (verdict.code == FaultCode::kServoOverload) {
    std::snprintf(text, fault_text_.size(), "servo overload, load %.2f", verdict.value);
  } else {
    std::snprintf(text, fault_text_.size(), "%.*s (%.0f)", static_cast<int>(name.size()),
                  name.data(), verdict.value);
  }
  return text;
}

void RobotController::ReportToleratedCorruption(const FeedbackVerdict& verdict,
                                                const hardware::JointFeedback& joint,
                                                std::int64_t now_us) {
  ControllerEvent event{EventKind::kFault, FaultCode::kServoCorrupt, FaultSeverity::kWarning};
  event.joint = static_cast<std::int8_t>(verdict.joint);
  event.time_us = now_us;
  events_.Push(event,
               "%s: %.0f corrupt replies tolerated, last good reading kept (%llu in all, %llu "
               "implausible readings)",
               kinematics::JointName(verdict.joint), verdict.value,
               static_cast<unsigned long long>(joint.corrupt_replies),
               static_cast<unsigned long long>(joint.implausible_readings));
}

void RobotController::HoldAfterInterruptedPick(std::int64_t now_us) {
  safety_.OnServoFault();
  SetMode(RobotMode::kSafeStop, now_us);
  status_.last_fault = FaultCode::kPickAborted;
  output_.tools = sequencer_.RestTools();
  output_.tools.cutter_on = false;
}

void RobotController::OnToolFault(std::string_view what, std::int64_t now_us) {
  safety_.OnServoFault();
  StopArm(RobotMode::kSafeStop, FaultCode::kToolFault, -1, what, now_us);
}

void RobotController::FollowLinkChanges(const SafetyDecision& decision, std::int64_t now_us) {
  if (decision.link == previous_link_) return;
  ControllerEvent event{EventKind::kFault, FaultCode::kOperatorLost, FaultSeverity::kWarning};
  event.time_us = now_us;
  if (decision.link == LinkState::kLost) {
    status_.has_target = false;  // never resume toward a target from before the loss
    events_.Push(event, "operator stream silent past %.0f ms: holding",
                 config_.safety().target_deadline_ms());
  } else if (decision.link == LinkState::kTimedOut) {
    event.severity = FaultSeverity::kError;
    events_.Push(event, "operator stream silent past %.0f ms: safe state",
                 config_.safety().safe_state_after_ms());
  } else if (decision.link == LinkState::kOk && previous_link_ != LinkState::kNever) {
    event.severity = FaultSeverity::kInfo;
    events_.Push(event, "operator stream back; re-arm (or tracking on) to follow again");
  }
  if (decision.link != LinkState::kOk) status_.last_fault = FaultCode::kOperatorLost;
  previous_link_ = decision.link;
}

bool RobotController::ModeGoal(const SafetyDecision& decision, JointVector* goal) const {
  switch (status_.mode) {
    case RobotMode::kZero:
      *goal = zero_joints_;
      return true;
    case RobotMode::kFruitDropping:
      *goal = basket_joints_;
      return true;
    case RobotMode::kPickingReady:
      break;
    default:
      return false;  // idle, stopped: hold where the arm is
  }
  if (!status_.tracking) {
    *goal = ready_joints_;
    return true;
  }
  if (decision.tracking_allowed && status_.has_target) {
    *goal = tracking_goal_;
    return true;
  }
  if (decision.link != LinkState::kTimedOut) return false;
  switch (config_.safety().safe_state()) {
    case config::SAFE_READY_POSE:
      *goal = ready_joints_;
      return true;
    case config::SAFE_ZERO_POSE:
      *goal = zero_joints_;
      return true;
    default:
      return false;
  }
}

void RobotController::EndPick(const HarvestStep& step, std::int64_t now_us) {
  const bool completed = step.finished == PickOutcome::kCompleted;
  ControllerEvent event{completed ? EventKind::kPickCompleted : EventKind::kPickAborted,
                        completed ? FaultCode::kNone : FaultCode::kPickAborted,
                        completed ? FaultSeverity::kInfo : FaultSeverity::kError};
  event.pick_number = pick_number_;
  event.duration_s = sequencer_.last_duration_s();
  event.time_us = now_us;
  status_.last_pick_duration_s = sequencer_.last_duration_s();
  status_.last_pick_time_us = now_us;
  if (completed) {
    ++status_.fruits_picked;
    events_.Push(event, "pick %u completed in %.2f s", pick_number_, event.duration_s);
  } else {
    ++status_.picks_aborted;
    status_.last_fault = FaultCode::kPickAborted;
    const std::string_view reason = AbortReasonName(step.abort_reason);
    events_.Push(event, "pick %u aborted after %.2f s: %.*s", pick_number_, event.duration_s,
                 static_cast<int>(reason.size()), reason.data());
  }
  status_.mode = RobotMode::kPickingReady;  // the tracking setting stays as it was
  if (!completed) status_.tracking = false;
  status_.has_target = false;
}

void RobotController::RunPick(const SafetyDecision& decision, std::int64_t now_us, double dt_s) {
  const bool link_down = decision.link == LinkState::kLost || decision.link == LinkState::kTimedOut;
  HarvestStep step;
  if (link_down && config_.safety().pick_on_link_loss() == config::PICK_ABORT) {
    step = sequencer_.Abort(AbortReason::kLinkLost, limiter_.position(), now_us);
  } else {
    const double tolerance = DegToRad(config_.motion().arrival_tolerance_deg());
    step = sequencer_.Update(now_us, limiter_.Arrived(pick_goal_, tolerance));
  }
  pick_goal_ = step.joint_goal;
  output_.tools = step.tools;
  if (step.finished != PickOutcome::kNone) EndPick(step, now_us);
  if (step.finished == PickOutcome::kAborted) {
    limiter_.Brake(dt_s);
  } else {
    limiter_.Step(pick_goal_, dt_s, status_.speed_scale);
  }
}

void RobotController::ConfirmPhaseRecorded(std::int64_t now_us) {
  sequencer_.ConfirmPhaseRecorded(now_us);
  status_.phase = sequencer_.phase();
}

const ControlOutput& RobotController::Tick(std::int64_t now_us, double dt_s) {
  const SafetyDecision decision = safety_.Evaluate(now_us);
  FollowLinkChanges(decision, now_us);
  status_.safety = decision;
  if (status_.mode == RobotMode::kPicking) {
    RunPick(decision, now_us, dt_s);
  } else if (joint_check_.active()) {
    RunJointCheck(decision, now_us, dt_s);
    output_.tools = sequencer_.RestTools();
  } else {
    JointVector goal;
    if (ModeGoal(decision, &goal)) {
      limiter_.Step(goal, dt_s, SpeedScaleFor(goal, now_us));
    } else {
      limiter_.Brake(dt_s);
    }
    if (pick_requested_until_us_ != 0) StartRequestedPick(now_us);
    // Stopped modes keep the gripper as it is (a held fruit is not dropped); the cutter is off.
    const bool stopped =
        status_.mode == RobotMode::kEmergencyStop || status_.mode == RobotMode::kSafeStop;
    if (!stopped) output_.tools = sequencer_.RestTools();
    output_.tools.cutter_on = false;
  }
  status_.phase = sequencer_.phase();
  status_.phase_to_record = sequencer_.phase_to_record();
  status_.arm_moving = limiter_.velocity().cwiseAbs().maxCoeff() > kMovingRadPerS;
  output_.setpoint = limiter_.position();
  output_.speed_rad_s = limiter_.velocity().cwiseAbs();
  return output_;
}

namespace {

// The joint farthest from `from` to `to`, and that distance (rad).
int FarthestJoint(const JointVector& from, const JointVector& to, double* distance_rad) {
  int joint = 0;
  *distance_rad = (to - from).cwiseAbs().maxCoeff(&joint);
  return joint;
}

}  // namespace

void RobotController::EngageFirstTarget(std::int64_t now_us) {
  const config::MotionConfig& motion = config_.motion();
  double distance = 0;
  const int joint = FarthestJoint(limiter_.position(), tracking_goal_, &distance);
  if (distance <= DegToRad(motion.engage_distance_deg())) {
    engage_ = Engage::kEngaged;
    return;
  }
  const std::string_view name = hardware::JointName(static_cast<hardware::Joint>(joint));
  ControllerEvent event{EventKind::kFault, FaultCode::kNone, FaultSeverity::kInfo};
  event.joint = static_cast<std::int8_t>(joint);
  event.time_us = now_us;
  if (motion.engage_far() == config::ENGAGE_REFUSE) {
    status_.tracking = false;
    status_.has_target = false;
    engage_ = Engage::kEngaged;
    event.code = FaultCode::kCommandRefused;
    event.severity = FaultSeverity::kWarning;
    events_.Push(event,
                 "tracking refused: target %.0f deg from the arm (%.*s, over %.0f); move "
                 "the hand to the arm's pose, tracking on again",
                 RadToDeg(distance), static_cast<int>(name.size()), name.data(),
                 motion.engage_distance_deg());
    return;
  }
  engage_ = Engage::kApproaching;
  events_.Push(event,
               "target %.0f deg from the arm (%.*s): approaching at %.0f %% speed until "
               "within %.0f deg",
               RadToDeg(distance), static_cast<int>(name.size()), name.data(),
               100 * motion.engage_speed_scale(), motion.engage_distance_deg());
}

double RobotController::SpeedScaleFor(const JointVector& goal, std::int64_t now_us) {
  const bool following = status_.tracking && status_.has_target && goal == tracking_goal_;
  if (engage_ != Engage::kApproaching || !following) return status_.speed_scale;
  const config::MotionConfig& motion = config_.motion();
  double distance = 0;
  FarthestJoint(limiter_.position(), goal, &distance);
  if (distance > DegToRad(motion.engage_distance_deg())) {
    return std::min(status_.speed_scale, motion.engage_speed_scale());
  }
  engage_ = Engage::kEngaged;
  ControllerEvent event{EventKind::kFault, FaultCode::kNone, FaultSeverity::kInfo};
  event.time_us = now_us;
  events_.Push(event, "engaged: within %.0f deg of the target, following at the set speed",
               motion.engage_distance_deg());
  return status_.speed_scale;
}

std::string_view RobotController::SelfCheckBlocker(std::int64_t now_us) {
  const RobotMode mode = status_.mode;
  // Stopped modes keep the gripper closed on a fruit; moving would swing it.
  if (output_.tools.gripper_deg != sequencer_.RestTools().gripper_deg) {
    return "the gripper is closed and may hold a fruit; open it first";
  }
  if (mode == RobotMode::kEmergencyStop || mode == RobotMode::kSafeStop) {
    return "the arm is stopped; send fault-reset first";
  }
  if (mode == RobotMode::kPicking) return "a pick is running";
  if (joint_check_.active()) return "the self-check is already running";
  if (status_.tracking) return "tracking is on; switch it off first";
  if (status_.arm_moving) return "the arm is still moving; wait until it stands";
  if (!feedback_ok_) return "servo feedback is missing or stale";
  if (safety_.Evaluate(now_us).link != LinkState::kOk) return "the operator link is not up";
  return joint_check_.Blocker(limiter_.position());
}

CommandResult RobotController::StartSelfCheck(std::int64_t now_us) {
  CheckPassiveItems(now_us);
  if (const std::string_view blocker = SelfCheckBlocker(now_us); !blocker.empty()) {
    return Refuse(CommandKind::kSelfCheck, blocker, now_us);
  }
  joint_check_.Start(limiter_.position(), now_us);
  status_.self_check.joint_motion = CheckResult::kRunning;
  status_.self_check.joints = joint_check_.results();
  ControllerEvent event{EventKind::kFault, FaultCode::kNone, FaultSeverity::kInfo};
  event.time_us = now_us;
  events_.Push(event, "self-check started: each joint steps %.1f deg at %.0f deg/s and back",
               config_.self_check().step_deg(), config_.self_check().speed_deg_s());
  return {true, {}};
}

void RobotController::RunJointCheck(const SafetyDecision& decision, std::int64_t now_us,
                                    double dt_s) {
  if (decision.link == LinkState::kLost || decision.link == LinkState::kTimedOut) {
    AbortJointCheck("operator link lost", now_us);
    limiter_.Brake(dt_s);
    return;
  }
  const double tolerance = DegToRad(config_.motion().arrival_tolerance_deg());
  const SelfCheckInput input{limiter_.position(), limiter_.Arrived(joint_check_.goal(), tolerance),
                             measured_, measured_load_};
  const SelfCheckEvent happened = joint_check_.Update(input, now_us);
  if (happened == SelfCheckEvent::kJointDone) {
    ReportJointCheck(joint_check_.last_finished(), now_us);
  } else if (happened == SelfCheckEvent::kQuestion) {
    ControllerEvent event{EventKind::kFault, FaultCode::kNone, FaultSeverity::kWarning};
    event.joint = static_cast<std::int8_t>(joint_check_.joint());
    event.time_us = now_us;
    joint_check_.DescribeQuestion(event.text.data(), event.text.size());
    events_.Push(event, "%s", event.text.data());
  }
  status_.self_check.joints = joint_check_.results();
  if (!joint_check_.active()) FinishJointCheck(now_us);
  limiter_.Step(joint_check_.goal(), dt_s, joint_check_.speed_scale());
}

void RobotController::ReportJointCheck(int joint, std::int64_t now_us) {
  const JointCheckResult& result = joint_check_.results()[joint];
  const bool failed = IsFailure(result.verdict);
  ControllerEvent event{EventKind::kFault, failed ? FaultCode::kSelfCheckFailed : FaultCode::kNone,
                        failed ? FaultSeverity::kError : FaultSeverity::kInfo};
  event.joint = static_cast<std::int8_t>(joint);
  event.time_us = now_us;
  DescribeJointCheck(joint, result, event.text.data(), event.text.size());
  events_.Push(event, "%s", event.text.data());
  if (failed) status_.last_fault = FaultCode::kSelfCheckFailed;
}

void RobotController::FinishJointCheck(std::int64_t now_us) {
  const bool passed = joint_check_.passed();
  joint_check_passed_ = joint_check_passed_ || passed;
  SelfCheck& check = status_.self_check;
  check.joint_motion = passed ? CheckResult::kPass : CheckResult::kFail;
  check.time_us = now_us;
  char failed[64] = "";
  char unjudged[64] = "";
  for (int j = 0; j < kinematics::kJointCount; ++j) {
    const JointCheckResult& r = check.joints[j];
    const bool unconfirmed = r.verdict == JointCheckVerdict::kPassed && !r.load_judged;
    char* list = IsFailure(r.verdict) ? failed : unconfirmed ? unjudged : nullptr;
    if (list == nullptr) continue;
    const std::size_t used = std::strlen(list);
    std::snprintf(list + used, sizeof failed - used, "%s%s", used ? ", " : "",
                  kinematics::JointName(j));
  }
  ControllerEvent event{EventKind::kFault, passed ? FaultCode::kNone : FaultCode::kSelfCheckFailed,
                        passed ? FaultSeverity::kInfo : FaultSeverity::kError};
  event.time_us = now_us;
  if (passed) {
    if (unjudged[0] != 0) {
      events_.Push(event, "self-check passed; the load cannot tell the direction of %s: watch it",
                   unjudged);
    } else {
      events_.Push(event, "self-check passed");
    }
  } else {
    events_.Push(event, "self-check FAILED on %s: see the joint lines; fix before tracking",
                 failed);
  }
}

void RobotController::AbortJointCheck(std::string_view why, std::int64_t now_us) {
  if (!joint_check_.active()) return;
  joint_check_.Abort();
  status_.self_check.joints = joint_check_.results();
  status_.self_check.joint_motion = CheckResult::kFail;
  status_.self_check.time_us = now_us;
  ControllerEvent event{EventKind::kFault, FaultCode::kSelfCheckFailed, FaultSeverity::kWarning};
  event.time_us = now_us;
  events_.Push(event, "self-check aborted (%.*s): the arm holds where it is",
               static_cast<int>(why.size()), why.data());
}

void RobotController::CheckPassiveItems(std::int64_t now_us) {
  const auto pass = [](bool ok) { return ok ? CheckResult::kPass : CheckResult::kFail; };
  const config::WorkspaceLimitsConfig& w = config_.workspace();
  bool reachable = true;
  for (double r : {w.min_radius_m(), w.max_radius_m()}) {
    for (double z : {w.min_height_m(), w.max_height_m()}) {
      for (double waist_deg : {w.min_waist_deg(), w.max_waist_deg()}) {
        const double a = DegToRad(waist_deg);
        const Eigen::Vector3d corner(r * std::cos(a), r * std::sin(a), z);
        reachable = reachable && ik_.Solve(corner, ready_joints_).ok();
      }
    }
  }
  SelfCheck& check = status_.self_check;
  check.communication = pass(feedback_ok_);
  check.hand_source = pass(safety_.Evaluate(now_us).link == LinkState::kOk);
  check.workspace = pass(reachable);
  check.time_us = now_us;
}

}  // namespace handpick::robot
