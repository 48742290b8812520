// End-to-end latency of targets from one robot's JointState stream: for each newly applied
// target, goal_write_time_us - applied_target_capture_time_us (both wall clock, µs).
#pragma once

#include <cstdint>
#include <optional>

#include "handpick_robot.h"

namespace handpick::monitor {

class TargetLatencyTracker {
 public:
  // The latency in milliseconds when `state` is the first one seen with a new
  // applied_target_seq; empty for a repeat of the same target (its goals are rewritten every
  // cycle, later), for seq 0 (no target yet), for missing times, and for the first state
  // observed (the target may have been applied before this monitor joined).
  std::optional<double> Observe(const handpick_JointState& state);

 private:
  std::optional<std::uint64_t> last_seq_;
};

}  // namespace handpick::monitor
