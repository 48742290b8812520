// One soak phase over the real programs on loopback DDS: robot_server on the simulated arm
// (JointState every control cycle), optionally N handpick-monitor processes subscribed to
// everything the stats view reads, and operator_station streaming scripted targets at the
// given rate without picks. Samples the robot's RSS once a second and its loop timing from
// JointState; returns the station's summary (end-to-end latency) with them.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/soak/loop_jitter_meter.h"
#include "tests/soak/rss_series.h"

namespace handpick::soak {

struct PhaseOptions {
  double seconds = 60;           // of streaming targets, after the warm-up
  double target_rate_hz = 1000;  // scripted hand frames = targets per second
  double loop_rate_hz = 100;     // robot control loop (control.loop_rate_hz)
  double warmup_s = 10;          // tracking before RSS and timing start counting
  int monitors = 0;              // handpick-monitor stats processes subscribed meanwhile
  int realtime_priority = 0;     // robot_server's and operator_station's --realtime-priority
  std::string label = "soak";    // robot id suffix and log prefix
  bool progress = true;          // one line on stderr per minute
};

struct PhaseResult {
  RssSeries robot_rss;
  LoopTiming loop;
  nlohmann::json station_summary;
  int monitors_reporting = 0;  // monitors whose report saw this robot's joint states
};

// Sets HANDPICK_SOURCE_DIR (the test profiles' location) to this tree when run outside ctest.
void UseThisSourceTreeByDefault();

// Runs one phase on `domain`; throws std::runtime_error naming the program that failed.
PhaseResult RunPhase(std::uint32_t domain, const PhaseOptions& options);

}  // namespace handpick::soak
