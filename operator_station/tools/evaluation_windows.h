// The time windows the filter evaluation looks at: hand tracks (runs of frames one filter state
// lives through), still windows (jitter), moving windows (lag) and reaches (overshoot), from
// the scripted operator's labels or detected from a reference trajectory's speed.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "operator_station/sources/scripted_plan.h"
#include "shared/hand/hand_pipeline.h"

namespace handpick::tools {

// A closed time interval, µs.
struct TimeInterval {
  std::int64_t start_us = 0;
  std::int64_t end_us = 0;
};

// Frame indices [begin, end).
struct IndexRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
};

// A reach of the scripted operator: when, and from where to where (ground truth, mm).
struct Reach {
  TimeInterval window;  // the movement plus a tail in which the filter may overshoot
  Eigen::Vector3d from_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_mm = Eigen::Vector3d::Zero();
};

struct EvaluationWindows {
  std::vector<TimeInterval> still;   // the hand holds still: jitter
  std::vector<TimeInterval> moving;  // the hand moves: lag
  std::vector<Reach> reaches;        // scripted reaches: overshoot
};

// Runs of consecutive frames the pipeline processed with a hand, split at every hand loss
// (the filters restart there), so each run is one continuous filter state.
std::vector<IndexRange> HandTracks(std::span<const hand::HandPipelineOutput> outputs);

// The frames of `track` whose timestamps lie in `interval` (timestamps increasing).
IndexRange FramesWithin(std::span<const std::int64_t> timestamps_us, IndexRange track,
                        const TimeInterval& interval);

// Scripted windows: still = the time not inside a reach, tap or hand loss, starting `settle_us`
// after the previous one and at least `min_still_us` long; moving = each reach plus `tail_us`;
// reaches from `truth_at` (the noise-free palm at a time) at the reach's start and end.
struct ScriptedWindowOptions {
  std::int64_t settle_us = 150'000;
  std::int64_t min_still_us = 200'000;
  std::int64_t tail_us = 250'000;
};
template <typename TruthAt>
EvaluationWindows ScriptedWindows(std::span<const sources::ScriptedEvent> events,
                                  std::int64_t duration_us, const ScriptedWindowOptions& options,
                                  TruthAt truth_at);

// The still windows of a scripted script (the complement of its busy intervals).
std::vector<TimeInterval> ScriptedStillWindows(std::span<const sources::ScriptedEvent> events,
                                               std::int64_t duration_us,
                                               const ScriptedWindowOptions& options);

// Detection on a reference trajectory (real recordings): still where its speed stays below
// still_below_mm_s for at least min_still_us; moving where it exceeds moving_above_mm_s for at
// least min_moving_us, widened by pad_us on each side (inside the track).
struct DetectionOptions {
  double still_below_mm_s = 20;
  std::int64_t min_still_us = 200'000;
  double moving_above_mm_s = 60;
  std::int64_t min_moving_us = 100'000;
  std::int64_t pad_us = 100'000;
};
EvaluationWindows DetectWindows(std::span<const std::int64_t> timestamps_us,
                                std::span<const Eigen::Vector3d> reference_mm,
                                std::span<const IndexRange> tracks,
                                const DetectionOptions& options);

// Speed of `positions_mm` at each sample of `track` by central differences, mm/s (one-sided at
// the ends; 0 for a single sample). The result has track.size() entries.
std::vector<double> SpeedsMmS(std::span<const std::int64_t> timestamps_us,
                              std::span<const Eigen::Vector3d> positions_mm, IndexRange track);

// ---- template implementation ----
template <typename TruthAt>
EvaluationWindows ScriptedWindows(std::span<const sources::ScriptedEvent> events,
                                  std::int64_t duration_us, const ScriptedWindowOptions& options,
                                  TruthAt truth_at) {
  EvaluationWindows windows;
  windows.still = ScriptedStillWindows(events, duration_us, options);
  for (const sources::ScriptedEvent& event : events) {
    if (event.kind != sources::ScriptedEventKind::kReach) continue;
    const TimeInterval window{event.start_us, event.end_us + options.tail_us};
    windows.moving.push_back(window);
    windows.reaches.push_back({window, truth_at(event.start_us), truth_at(event.end_us)});
  }
  return windows;
}

}  // namespace handpick::tools
