// What a station session achieved, for the closing summary (text for people, JSON for scripts).
#pragma once

#include <cstdint>
#include <string>

#include "shared/stats/sample_stats.h"

namespace handpick::station {

struct SessionSummary {
  std::uint64_t frames = 0;
  std::uint64_t hand_frames = 0;
  std::uint64_t harvest_gestures = 0;  // harvest triggers sent
  std::uint32_t fruits_total = 0;      // fruits the scripted operator visits, else gestures
  std::uint32_t fruits_picked = 0;
  std::uint32_t picks_aborted = 0;
  double mean_pick_s = 0;       // the automatic pick, gesture to return
  double time_per_fruit_s = 0;  // session time from tracking on, per picked fruit
  stats::Summary latency_ms;    // hand frame captured → goal written to the servo bus
  // How the robot measured it across the two clocks, e.g. "one-way, offset-corrected ±0.2 ms".
  std::string latency_method;
  double link_round_trip_ms = -1;  // the best round trip of the last window; -1 not measured
  std::uint64_t faults = 0;        // faults of severity error or worse
  double duration_s = 0;
  bool robot_seen = false;
  std::uint64_t session_id = 0;  // this station run's (random) session

  std::string ToJson() const;
  std::string ToText() const;
};

}  // namespace handpick::station
