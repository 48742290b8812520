// What `handpick-monitor stats` measured over a window, per robot, and its two renderings.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shared/stats/sample_stats.h"

namespace handpick::monitor {

struct RobotStatsReport {
  std::string robot_id;
  // Per newly applied target: JointState.applied_target_latency_us, measured by the robot
  // across the two clocks (one-way, offset-corrected).
  stats::Summary latency_ms;
  std::uint64_t latency_dropped = 0;  // samples beyond the series capacity (counted only)
  std::uint64_t targets = 0;          // TargetPose samples
  double target_rate_hz = 0;          // from the senders' send_mono_us (RateMeter)
  std::uint64_t joint_states = 0;
  double joint_state_rate_hz = 0;     // from JointState.mono_us (the robot's own clock)
  std::uint64_t picks_completed = 0;  // HarvestEvent COMPLETED of a whole pick (PHASE_IDLE)
  std::uint64_t picks_aborted = 0;    // OUTCOME_ABORTED
  std::uint64_t picks_timed_out = 0;  // OUTCOME_TIMEOUT
  stats::Summary pick_duration_ms;    // of the completed picks
  std::map<std::string, std::uint64_t> faults_raised;  // by IDL code name (Fault.active)
};

struct StatsReport {
  double seconds = 0;                    // length of the window
  std::vector<RobotStatsReport> robots;  // sorted by robot id
};

// {"seconds": S, "robots": {"arm1": {"latency_ms": {"count", "mean", "p50", "p90", "p99",
// "max", "min"}, "target_rate_hz", "targets", "joint_state_rate_hz", "joint_states",
// "picks": {"completed", "aborted", "timed_out", "duration_ms": {...}}, "faults": {...}}}}
nlohmann::json ToJson(const StatsReport& report);
nlohmann::json ToJson(const stats::Summary& summary);

// A few lines per robot for a terminal.
std::string FormatStatsText(const StatsReport& report);

}  // namespace handpick::monitor
