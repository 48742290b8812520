#include "operator_station/station/session_summary.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace handpick::station {

std::string SessionSummary::ToJson() const {
  nlohmann::json j = {
      {"fruits_total", fruits_total},
      {"fruits_picked", fruits_picked},
      {"picks_aborted", picks_aborted},
      {"mean_pick_s", mean_pick_s},
      {"time_per_fruit_s", time_per_fruit_s},
      {"latency_ms",
       {{"p50", latency_ms.p50},
        {"p99", latency_ms.p99},
        {"max", latency_ms.max},
        {"samples", latency_ms.count},
        {"method", latency_method}}},
      {"link_round_trip_ms", link_round_trip_ms},
      {"faults", faults},
      {"frames", frames},
      {"hand_frames", hand_frames},
      {"harvest_gestures", harvest_gestures},
      {"duration_s", duration_s},
      {"robot_seen", robot_seen},
      {"session_id", session_id},
  };
  return j.dump();
}

std::string SessionSummary::ToText() const {
  char text[512];
  std::snprintf(
      text, sizeof text,
      "session summary: %u of %u fruits picked (%u aborted) in %.1f s\n"
      "  time per fruit %.2f s, automatic pick %.2f s on average\n"
      "  latency hand frame -> servo goal: p50 %.3f ms, p99 %.3f ms, max %.3f ms "
      "(%zu samples, %s)\n"
      "  faults %llu, harvest gestures %llu, frames %llu (%llu with a hand)",
      fruits_picked, fruits_total, picks_aborted, duration_s, time_per_fruit_s, mean_pick_s,
      latency_ms.p50, latency_ms.p99, latency_ms.max, latency_ms.count, latency_method.c_str(),
      static_cast<unsigned long long>(faults), static_cast<unsigned long long>(harvest_gestures),
      static_cast<unsigned long long>(frames), static_cast<unsigned long long>(hand_frames));
  return text;
}

}  // namespace handpick::station
