#include "operator_station/tools/target_steps.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "operator_station/tools/evaluation_windows.h"

namespace handpick::tools {

TargetSteps MeasureTargetSteps(std::span<const hand::HandPipelineOutput> outputs) {
  TargetSteps steps;
  for (const IndexRange& track : HandTracks(outputs)) {
    ++steps.tracks;
    for (std::size_t i = track.begin + 1; i < track.end; ++i) {
      if (!outputs[i].target || !outputs[i - 1].target) continue;
      const double step_mm =
          (outputs[i].target->position_m - outputs[i - 1].target->position_m).norm() * 1e3;
      const double interval_ms =
          static_cast<double>(outputs[i].timestamp_us - outputs[i - 1].timestamp_us) * 1e-3;
      ++steps.steps;
      steps.max_interval_ms = std::max(steps.max_interval_ms, interval_ms);
      steps.max_speed_m_s = std::max(steps.max_speed_m_s, step_mm / interval_ms);
      if (step_mm > steps.max_step_mm) {
        steps.max_step_mm = step_mm;
        steps.max_step_interval_ms = interval_ms;
      }
    }
  }
  return steps;
}

double MaxMappingGain(const config::MappingConfig& mapping) {
  const auto& box = mapping.box();
  const auto& ws = mapping.workspace();
  const double sweep_rad =
      std::abs(ws.waist_right_deg() - ws.waist_left_deg()) * std::numbers::pi / 180;
  return std::max({sweep_rad * ws.max_radius_m() * 1e3 / box.width_mm(),
                   (ws.max_height_m() - ws.min_height_m()) * 1e3 / box.height_mm(),
                   (ws.max_radius_m() - ws.min_radius_m()) * 1e3 / box.depth_mm()});
}

}  // namespace handpick::tools
