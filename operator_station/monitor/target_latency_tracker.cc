#include "operator_station/monitor/target_latency_tracker.h"

namespace handpick::monitor {

std::optional<double> TargetLatencyTracker::Observe(const handpick_JointState& state) {
  const std::uint64_t seq = state.applied_target_seq;
  const bool first_observed = !last_seq_.has_value();
  const bool same_target = last_seq_ == seq;
  last_seq_ = seq;
  if (first_observed || same_target || seq == 0) return std::nullopt;
  if (state.applied_target_latency_us < 0) return std::nullopt;
  return static_cast<double>(state.applied_target_latency_us) / 1000.0;
}

}  // namespace handpick::monitor
