#include "robot_server/core/joint_self_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace handpick::robot {
namespace {

using kinematics::DegToRad;
using kinematics::RadToDeg;

std::int64_t MsToUs(std::uint32_t ms) { return static_cast<std::int64_t>(ms) * 1000; }

std::array<double, hardware::kJointCount> ToArray(const JointVector& v) {
  return {v[0], v[1], v[2], v[3]};
}

bool HasMeasurement(JointCheckVerdict verdict) {
  return verdict != JointCheckVerdict::kNotRun && verdict != JointCheckVerdict::kRunning &&
         verdict != JointCheckVerdict::kAwaitingAnswer && verdict != JointCheckVerdict::kAborted;
}

}  // namespace

std::string_view JointCheckVerdictName(JointCheckVerdict verdict) {
  switch (verdict) {
    case JointCheckVerdict::kNotRun:
      return "not run";
    case JointCheckVerdict::kRunning:
      return "running";
    case JointCheckVerdict::kPassed:
      return "passed";
    case JointCheckVerdict::kConfirmed:
      return "confirmed by eye";
    case JointCheckVerdict::kAwaitingAnswer:
      return "waiting for y/n";
    case JointCheckVerdict::kNoFollow:
      return "reading stayed";
    case JointCheckVerdict::kReversed:
      return "reading moved opposite";
    case JointCheckVerdict::kFellShort:
      return "fell short";
    case JointCheckVerdict::kLagging:
      return "lagged";
    case JointCheckVerdict::kLoadDisagrees:
      return "load vs gravity wrong";
    case JointCheckVerdict::kDenied:
      return "person saw it wrong";
    case JointCheckVerdict::kUnanswered:
      return "no y/n answer";
    case JointCheckVerdict::kAborted:
      return "aborted";
  }
  return "unknown";
}

bool IsPass(JointCheckVerdict verdict) {
  return verdict == JointCheckVerdict::kPassed || verdict == JointCheckVerdict::kConfirmed;
}

bool IsFailure(JointCheckVerdict verdict) {
  return verdict != JointCheckVerdict::kNotRun && verdict != JointCheckVerdict::kRunning &&
         verdict != JointCheckVerdict::kAwaitingAnswer && !IsPass(verdict);
}

JointSelfCheck::JointSelfCheck(const config::SelfCheckConfig& config,
                               const kinematics::ArmModel& arm,
                               const hardware::GravityLoadModel& gravity,
                               const JointVector& max_speed_rad_s)
    : config_(config), arm_(arm), gravity_(gravity), max_speed_rad_s_(max_speed_rad_s) {}

std::string_view JointSelfCheck::Blocker(const JointVector& pose) {
  const double step = DegToRad(config_.step_deg());
  const double margin = DegToRad(config_.limit_margin_deg());
  for (int j = 0; j < kinematics::kJointCount; ++j) {
    const kinematics::JointModel& limits = arm_.joint(j);
    const bool up = pose[j] + step <= limits.max_rad - margin;
    const bool down = pose[j] - step >= limits.min_rad + margin;
    if (up || down) continue;
    std::snprintf(reason_.data(), reason_.size(),
                  "%s at %.1f deg is too near its limits %.0f..%.0f deg for a %.1f deg step",
                  kinematics::JointName(j), RadToDeg(pose[j]), RadToDeg(limits.min_rad),
                  RadToDeg(limits.max_rad), config_.step_deg());
    return reason_.data();
  }
  return {};
}

void JointSelfCheck::Start(const JointVector& pose, std::int64_t now_us) {
  start_ = pose;
  goal_ = pose;
  results_.fill({});
  last_finished_ = -1;
  BeginJoint(0, now_us);
}

void JointSelfCheck::BeginJoint(int joint, std::int64_t now_us) {
  joint_ = joint;
  const double step = DegToRad(config_.step_deg());
  const double margin = DegToRad(config_.limit_margin_deg());
  JointCheckResult& result = results_[joint];
  result = {};
  result.verdict = JointCheckVerdict::kRunning;
  // Upward where there is room: the same sign every run makes results comparable.
  result.step_rad = start_[joint] + step <= arm_.joint(joint).max_rad - margin ? step : -step;
  speed_scale_ = std::min(1.0, DegToRad(config_.speed_deg_s()) / max_speed_rad_s_[joint]);
  goal_ = start_;
  Enter(Phase::kRestBefore, now_us);
}

void JointSelfCheck::Enter(Phase phase, std::int64_t now_us) {
  phase_ = phase;
  phase_start_us_ = now_us;
  load_sum_ = 0;
  load_samples_ = 0;
}

SelfCheckEvent JointSelfCheck::Update(const SelfCheckInput& input, std::int64_t now_us) {
  if (phase_ == Phase::kIdle) return SelfCheckEvent::kNone;
  JointCheckResult& result = results_[joint_];
  const std::int64_t elapsed_us = now_us - phase_start_us_;
  const std::int64_t dwell_us = MsToUs(config_.dwell_ms());
  const double reading = input.position[joint_];
  switch (phase_) {
    case Phase::kRestBefore:
      if (elapsed_us < dwell_us) return SelfCheckEvent::kNone;
      reading_before_ = reading;
      goal_[joint_] = start_[joint_] + result.step_rad;
      Enter(Phase::kOut, now_us);
      return SelfCheckEvent::kNone;
    case Phase::kOut:
    case Phase::kBack:
      result.max_lag_rad = std::max(result.max_lag_rad, std::abs(input.setpoint[joint_] - reading));
      if (input.arrived) Enter(phase_ == Phase::kOut ? Phase::kHoldOut : Phase::kHoldBack, now_us);
      return SelfCheckEvent::kNone;
    case Phase::kHoldOut: {
      // The servo catches up during the first half of the dwell; the load is averaged after.
      if (2 * elapsed_us >= dwell_us) {
        load_sum_ += input.load[joint_];
        ++load_samples_;
      }
      const bool there =
          std::abs(goal_[joint_] - reading) <= DegToRad(config_.follow_tolerance_deg());
      const std::int64_t timeout_us = std::max(dwell_us, MsToUs(config_.settle_timeout_ms()));
      if (elapsed_us < dwell_us || (!there && elapsed_us < timeout_us))
        return SelfCheckEvent::kNone;
      JudgeOut(input);
      return LeaveStep(now_us);
    }
    case Phase::kAwaitAnswer:
      if (answer_ != Reply::kNone) {
        result.verdict =
            answer_ == Reply::kYes ? JointCheckVerdict::kConfirmed : JointCheckVerdict::kDenied;
      } else if (elapsed_us >= MsToUs(config_.confirm_timeout_ms())) {
        result.verdict = JointCheckVerdict::kUnanswered;
      } else {
        return SelfCheckEvent::kNone;
      }
      goal_[joint_] = start_[joint_];
      Enter(Phase::kBack, now_us);
      return SelfCheckEvent::kNone;
    case Phase::kHoldBack:
      if (elapsed_us < dwell_us) return SelfCheckEvent::kNone;
      return FinishJoint(now_us);
    case Phase::kIdle:
      break;
  }
  return SelfCheckEvent::kNone;
}

SelfCheckEvent JointSelfCheck::LeaveStep(std::int64_t now_us) {
  JointCheckResult& result = results_[joint_];
  if (config_.confirm_by_eye() && result.verdict == JointCheckVerdict::kPassed &&
      !result.load_judged) {
    result.verdict = JointCheckVerdict::kAwaitingAnswer;
    answer_ = Reply::kNone;
    Enter(Phase::kAwaitAnswer, now_us);
    return SelfCheckEvent::kQuestion;
  }
  goal_[joint_] = start_[joint_];
  Enter(Phase::kBack, now_us);
  return SelfCheckEvent::kNone;
}

bool JointSelfCheck::Answer(bool moved_as_asked) {
  if (phase_ != Phase::kAwaitAnswer) return false;
  answer_ = moved_as_asked ? Reply::kYes : Reply::kNo;
  return true;
}

void JointSelfCheck::DescribeQuestion(char* out, std::size_t size) const {
  // Positive angles by the arm's D-H frames: the waist turns about the upward z axis, the
  // pitch joints raise their link.
  constexpr std::array<std::array<const char*, 2>, hardware::kJointCount> kMotions = {{
      {"turn counter-clockwise (seen from above)", "turn clockwise (seen from above)"},
      {"rise", "lower"},
      {"lift the forearm", "lower the forearm"},
      {"tip the hand up", "tip the hand down"},
  }};
  const bool positive = results_[joint_].step_rad > 0;
  std::snprintf(out, size, "self-check: did the %s just %s? answer y or n",
                kinematics::JointName(joint_), kMotions[joint_][positive ? 0 : 1]);
}

void JointSelfCheck::JudgeOut(const SelfCheckInput& input) {
  JointCheckResult& result = results_[joint_];
  const double tolerance = DegToRad(config_.follow_tolerance_deg());
  result.moved_rad = input.position[joint_] - reading_before_;
  result.load = load_samples_ > 0 ? load_sum_ / load_samples_ : input.load[joint_];
  JudgeLoad(&result);
  const double along = result.step_rad > 0 ? result.moved_rad : -result.moved_rad;
  if (along <= -tolerance) {
    result.verdict = JointCheckVerdict::kReversed;
  } else if (std::abs(result.moved_rad) < tolerance) {
    result.verdict = JointCheckVerdict::kNoFollow;
  } else if (std::abs(result.moved_rad - result.step_rad) > tolerance) {
    result.verdict = JointCheckVerdict::kFellShort;
  } else if (result.max_lag_rad > DegToRad(config_.max_lag_deg())) {
    result.verdict = JointCheckVerdict::kLagging;
  } else if (result.load_judged && !(result.load * result.expected_load > 0 &&
                                     std::abs(result.load) >= config_.min_load_share() *
                                                                  std::abs(result.expected_load))) {
    result.verdict = JointCheckVerdict::kLoadDisagrees;
  } else {
    result.verdict = JointCheckVerdict::kPassed;
  }
}

void JointSelfCheck::JudgeLoad(JointCheckResult* result) const {
  result->expected_load = gravity_.Loads(ToArray(goal_))[joint_];
  result->load_judged = std::abs(result->expected_load) >= config_.min_gravity_load();
}

SelfCheckEvent JointSelfCheck::FinishJoint(std::int64_t now_us) {
  last_finished_ = joint_;
  if (joint_ + 1 < kinematics::kJointCount) {
    BeginJoint(joint_ + 1, now_us);
  } else {
    goal_ = start_;
    phase_ = Phase::kIdle;
  }
  return SelfCheckEvent::kJointDone;
}

void JointSelfCheck::Abort() {
  if (phase_ == Phase::kIdle) return;
  for (int j = joint_; j < kinematics::kJointCount; ++j) {
    results_[j].verdict = JointCheckVerdict::kAborted;
  }
  phase_ = Phase::kIdle;
}

bool JointSelfCheck::passed() const {
  return std::all_of(results_.begin(), results_.end(),
                     [](const JointCheckResult& r) { return IsPass(r.verdict); });
}

void DescribeJointMeasurement(const JointCheckResult& result, char* out, std::size_t size) {
  if (result.verdict == JointCheckVerdict::kNotRun ||
      result.verdict == JointCheckVerdict::kRunning ||
      result.verdict == JointCheckVerdict::kAborted) {
    const std::string_view verdict = JointCheckVerdictName(result.verdict);
    std::snprintf(out, size, "%.*s", static_cast<int>(verdict.size()), verdict.data());
    return;
  }
  // Clamped so the worst line still fits; 99.9 reads as "that far or more".
  const double moved_deg = std::clamp(RadToDeg(result.moved_rad), -99.9, 99.9);
  const double lag_deg = std::min(RadToDeg(result.max_lag_rad), 99.9);
  char gravity[16] = "~0";  // too small to tell a direction
  if (result.load_judged) std::snprintf(gravity, sizeof gravity, "%+.2f", result.expected_load);
  std::snprintf(out, size, "%+.1f/%+.1f deg lag %.1f load %+.2f grav %s", moved_deg,
                RadToDeg(result.step_rad), lag_deg, result.load, gravity);
}

void DescribeJointCheck(int joint, const JointCheckResult& result, char* out, std::size_t size) {
  const std::string_view verdict = JointCheckVerdictName(result.verdict);
  const bool measured = HasMeasurement(result.verdict);
  char measurement[64] = "";
  if (measured) DescribeJointMeasurement(result, measurement, sizeof measurement);
  std::snprintf(out, size, "self-check %s: %.*s%s%s", kinematics::JointName(joint),
                static_cast<int>(verdict.size()), verdict.data(), measured ? ": " : "",
                measurement);
}

}  // namespace handpick::robot
