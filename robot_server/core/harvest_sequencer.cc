#include "robot_server/core/harvest_sequencer.h"

#include <utility>

namespace handpick::robot {
namespace {

enum class JointTarget : std::uint8_t { kStart, kRetreat, kBasket };
enum class Gripper : std::uint8_t { kOpen, kClosed };
enum class Twist : std::uint8_t { kRest, kTurned };
enum class DoneWhen : std::uint8_t { kToolsSettled, kCutDone, kArmArrived };

// One row per phase: where the arm is, what the tools do, and when the phase is over.
struct PhaseSpec {
  HarvestPhase phase;
  JointTarget joints;
  Gripper gripper;
  Twist twist;
  bool cutter_on;
  DoneWhen done_when;
};

constexpr PhaseSpec kPhases[] = {
    {HarvestPhase::kGrip, JointTarget::kStart, Gripper::kClosed, Twist::kRest, false, DoneWhen::kToolsSettled},
    {HarvestPhase::kCut, JointTarget::kStart, Gripper::kClosed, Twist::kRest, true, DoneWhen::kCutDone},
    {HarvestPhase::kTwist, JointTarget::kStart, Gripper::kClosed, Twist::kTurned, false, DoneWhen::kToolsSettled},
    {HarvestPhase::kRetreat, JointTarget::kRetreat, Gripper::kClosed, Twist::kTurned, false, DoneWhen::kArmArrived},
    {HarvestPhase::kToBasket, JointTarget::kBasket, Gripper::kClosed, Twist::kTurned, false, DoneWhen::kArmArrived},
    {HarvestPhase::kRelease, JointTarget::kBasket, Gripper::kOpen, Twist::kRest, false, DoneWhen::kToolsSettled},
    {HarvestPhase::kReturn, JointTarget::kStart, Gripper::kOpen, Twist::kRest, false, DoneWhen::kArmArrived},
};

const PhaseSpec& SpecOf(HarvestPhase phase) {
  return kPhases[static_cast<int>(phase) - static_cast<int>(HarvestPhase::kGrip)];
}

}  // namespace

std::string_view HarvestPhaseName(HarvestPhase phase) {
  switch (phase) {
    case HarvestPhase::kIdle: return "idle";
    case HarvestPhase::kGrip: return "grip";
    case HarvestPhase::kCut: return "cut";
    case HarvestPhase::kTwist: return "twist";
    case HarvestPhase::kRetreat: return "retreat";
    case HarvestPhase::kToBasket: return "to basket";
    case HarvestPhase::kRelease: return "release";
    case HarvestPhase::kReturn: return "return";
  }
  return "unknown";
}

std::string_view AbortReasonName(AbortReason reason) {
  switch (reason) {
    case AbortReason::kNone: return "none";
    case AbortReason::kStepTimeout: return "step timed out";
    case AbortReason::kEmergencyStop: return "emergency stop";
    case AbortReason::kLinkLost: return "operator link lost";
    case AbortReason::kServoFault: return "servo fault";
    case AbortReason::kCommand: return "aborted by command";
  }
  return "unknown";
}

HarvestSequencer::HarvestSequencer(const config::HarvestConfig& config) : config_(config) {}

ToolCommand HarvestSequencer::RestTools() const {
  return {config_.gripper_open_deg(), config_.twist_rest_deg(), false};
}

void HarvestSequencer::Start(const PickPlan& plan, std::int64_t now_us) {
  plan_ = plan;
  hold_ = plan.start;  // before the grip takes effect, the arm holds where the pick begins
  pick_start_us_ = now_us;
  Enter(HarvestPhase::kGrip, now_us);
}

void HarvestSequencer::Enter(HarvestPhase phase, std::int64_t now_us) {
  if (record_first_) {
    held_ = Current();
    awaiting_record_ = true;
  }
  phase_ = phase;
  phase_start_us_ = now_us;
}

void HarvestSequencer::ConfirmPhaseRecorded(std::int64_t now_us) {
  if (!awaiting_record_) return;
  awaiting_record_ = false;
  took_effect_ = true;
  phase_start_us_ = now_us;
}

HarvestStep HarvestSequencer::Current() const {
  if (awaiting_record_) return held_;
  HarvestStep step;
  step.phase = phase_;
  if (phase_ == HarvestPhase::kIdle) {
    step.joint_goal = hold_;
    step.tools = RestTools();
    return step;
  }
  const PhaseSpec& spec = SpecOf(phase_);
  step.joint_goal = spec.joints == JointTarget::kStart     ? plan_.start
                    : spec.joints == JointTarget::kRetreat ? plan_.retreat
                                                           : plan_.basket;
  step.tools.gripper_deg =
      spec.gripper == Gripper::kClosed ? config_.gripper_closed_deg() : config_.gripper_open_deg();
  step.tools.twist_deg =
      spec.twist == Twist::kTurned ? config_.twist_turn_deg() : config_.twist_rest_deg();
  step.tools.cutter_on = spec.cutter_on;
  return step;
}

bool HarvestSequencer::PhaseDone(std::int64_t now_us, bool arm_arrived) const {
  const double elapsed_ms = static_cast<double>(now_us - phase_start_us_) / 1000.0;
  switch (SpecOf(phase_).done_when) {
    case DoneWhen::kToolsSettled: return elapsed_ms >= config_.tool_settle_ms();
    case DoneWhen::kCutDone: return elapsed_ms >= config_.cut_ms();
    case DoneWhen::kArmArrived: return arm_arrived;
  }
  return false;
}

HarvestStep HarvestSequencer::Update(std::int64_t now_us, bool arm_arrived) {
  if (phase_ == HarvestPhase::kIdle) return Current();
  // As when entered without a record: the phase's goal goes out once before the arm's arrival
  // (which so far refers to the goal before) can end it.
  if (std::exchange(took_effect_, false)) return Current();
  const double elapsed_ms = static_cast<double>(now_us - phase_start_us_) / 1000.0;
  if (awaiting_record_ || !PhaseDone(now_us, arm_arrived)) {
    if (elapsed_ms > config_.step_timeout_ms()) {
      hold_ = Current().joint_goal;
      return Finish(PickOutcome::kAborted, AbortReason::kStepTimeout, now_us);
    }
    return Current();
  }
  if (phase_ == HarvestPhase::kReturn) {
    hold_ = plan_.start;
    return Finish(PickOutcome::kCompleted, AbortReason::kNone, now_us);
  }
  Enter(static_cast<HarvestPhase>(static_cast<int>(phase_) + 1), now_us);
  return Current();
}

HarvestStep HarvestSequencer::Abort(AbortReason reason, const JointVector& hold,
                                    std::int64_t now_us) {
  hold_ = hold;
  if (phase_ == HarvestPhase::kIdle) return Current();
  return Finish(PickOutcome::kAborted, reason, now_us);
}

HarvestStep HarvestSequencer::Finish(PickOutcome outcome, AbortReason reason,
                                     std::int64_t now_us) {
  last_duration_s_ = static_cast<double>(now_us - pick_start_us_) / 1e6;
  awaiting_record_ = false;
  took_effect_ = false;
  phase_ = HarvestPhase::kIdle;
  HarvestStep step = Current();
  step.finished = outcome;
  step.abort_reason = reason;
  return step;
}

}  // namespace handpick::robot
