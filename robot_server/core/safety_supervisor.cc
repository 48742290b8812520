#include "robot_server/core/safety_supervisor.h"

namespace handpick::robot {

std::string_view LinkStateName(LinkState state) {
  switch (state) {
    case LinkState::kNever: return "never connected";
    case LinkState::kOk: return "ok";
    case LinkState::kLost: return "operator lost";
    case LinkState::kTimedOut: return "operator lost, safe state";
  }
  return "unknown";
}

SafetySupervisor::SafetySupervisor(const config::SafetyConfig& config)
    : deadline_us_(static_cast<std::int64_t>(config.target_deadline_ms() * 1000.0)),
      safe_after_us_(static_cast<std::int64_t>(config.safe_state_after_ms() * 1000.0)) {}

void SafetySupervisor::OnOperatorSample(std::int64_t now_us) {
  seen_operator_ = true;
  last_sample_us_ = now_us;
}

LinkState SafetySupervisor::LinkAt(std::int64_t now_us) const {
  if (!seen_operator_) return LinkState::kNever;
  const std::int64_t silence = now_us - last_sample_us_;
  if (silence > safe_after_us_) return LinkState::kTimedOut;
  if (silence > deadline_us_) return LinkState::kLost;
  return LinkState::kOk;
}

bool SafetySupervisor::OnFaultReset(std::int64_t now_us) {
  if (LinkAt(now_us) != LinkState::kOk) return false;
  estop_latched_ = false;
  fault_latched_ = false;
  return true;
}

bool SafetySupervisor::OnReArm(std::int64_t now_us) {
  if (LinkAt(now_us) != LinkState::kOk) return false;
  rearm_required_ = false;
  return true;
}

SafetyDecision SafetySupervisor::Evaluate(std::int64_t now_us) {
  SafetyDecision d;
  d.link = LinkAt(now_us);
  if (d.link == LinkState::kLost || d.link == LinkState::kTimedOut) rearm_required_ = true;
  d.estop_latched = estop_latched_;
  d.fault_latched = fault_latched_;
  d.rearm_required = rearm_required_;
  d.tracking_allowed =
      d.link == LinkState::kOk && !rearm_required_ && !estop_latched_ && !fault_latched_;
  return d;
}

}  // namespace handpick::robot
