// End-to-end latency of targets from one robot's JointState stream: for each newly applied
// target, the robot's own figure (applied_target_latency_us), measured across the station's
// and the robot's clocks with the offset of their echo exchange; a difference of the two
// machines' wall clocks would be off by however far apart they are.
#pragma once

#include <cstdint>
#include <optional>

#include "handpick_robot.h"

namespace handpick::monitor {

class TargetLatencyTracker {
 public:
  // The latency in milliseconds when `state` is the first one seen with a new
  // applied_target_seq; empty for a repeat of the same target (its goals are rewritten every
  // cycle, later), for seq 0 (no target yet), for an unmeasured latency (-1: no clock
  // exchange yet), and for the first state
  // observed (the target may have been applied before this monitor joined).
  std::optional<double> Observe(const handpick_JointState& state);

 private:
  std::optional<std::uint64_t> last_seq_;
};

}  // namespace handpick::monitor
