// How smoothly the mapped target moves: the largest step between consecutive frames of one
// hand track (a re-acquired hand starts a new track, it is not a step), in millimetres, and
// the target speed that step implies.
#pragma once

#include <cstddef>
#include <span>

#include "handpick/config/hand.pb.h"
#include "shared/hand/hand_pipeline.h"

namespace handpick::tools {

struct TargetSteps {
  double max_step_mm = 0;           // largest |target(i) − target(i−1)| within a track
  double max_step_interval_ms = 0;  // the frame interval of that step
  double max_speed_m_s = 0;         // largest step / interval
  double max_interval_ms = 0;       // largest frame interval inside a track
  std::size_t steps = 0;
  std::size_t tracks = 0;
};

TargetSteps MeasureTargetSteps(std::span<const hand::HandPipelineOutput> outputs);

// The fastest a deliberate hand movement goes (fast waving peaks near 2-3 m/s), mm/s.
inline constexpr double kMaxHandSpeedMmS = 3000;

// Target speed per unit palm speed at most (m/s per m/s): the largest of the waist sweep at the
// far radius over the box width, the height span over the box height and the radius span over
// the box depth.
double MaxMappingGain(const config::MappingConfig& mapping);

}  // namespace handpick::tools
