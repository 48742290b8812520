#include "operator_station/tools/evaluation_windows.h"

#include <algorithm>

namespace handpick::tools {
namespace {

// The frames of `track` where `keep(speed)` holds for at least `min_us`, as index ranges.
template <typename Keep>
std::vector<IndexRange> RunsWhere(std::span<const std::int64_t> t_us,
                                  std::span<const double> speeds, IndexRange track,
                                  std::int64_t min_us, Keep keep) {
  std::vector<IndexRange> runs;
  std::size_t i = 0;
  while (i < speeds.size()) {
    if (!keep(speeds[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < speeds.size() && keep(speeds[j])) ++j;
    const IndexRange run{track.begin + i, track.begin + j};
    if (t_us[run.end - 1] - t_us[run.begin] >= min_us) runs.push_back(run);
    i = j;
  }
  return runs;
}

// Joins overlapping or touching intervals of a sorted list.
std::vector<TimeInterval> Merged(std::vector<TimeInterval> intervals) {
  std::sort(intervals.begin(), intervals.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.start_us < b.start_us; });
  std::vector<TimeInterval> merged;
  for (const TimeInterval& interval : intervals) {
    if (!merged.empty() && interval.start_us <= merged.back().end_us) {
      merged.back().end_us = std::max(merged.back().end_us, interval.end_us);
    } else {
      merged.push_back(interval);
    }
  }
  return merged;
}

}  // namespace

std::vector<IndexRange> HandTracks(std::span<const hand::HandPipelineOutput> outputs) {
  std::vector<IndexRange> tracks;
  std::size_t i = 0;
  while (i < outputs.size()) {
    if (outputs[i].status != hand::FrameStatus::kHand) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < outputs.size() && outputs[j].status == hand::FrameStatus::kHand &&
           outputs[j].counters.hand_losses == outputs[i].counters.hand_losses) {
      ++j;
    }
    tracks.push_back({i, j});
    i = j;
  }
  return tracks;
}

IndexRange FramesWithin(std::span<const std::int64_t> timestamps_us, IndexRange track,
                        const TimeInterval& interval) {
  const auto first = timestamps_us.begin() + static_cast<std::ptrdiff_t>(track.begin);
  const auto last = timestamps_us.begin() + static_cast<std::ptrdiff_t>(track.end);
  const auto begin = std::lower_bound(first, last, interval.start_us);
  const auto end = std::upper_bound(begin, last, interval.end_us);
  return {static_cast<std::size_t>(begin - timestamps_us.begin()),
          static_cast<std::size_t>(end - timestamps_us.begin())};
}

std::vector<TimeInterval> ScriptedStillWindows(std::span<const sources::ScriptedEvent> events,
                                               std::int64_t duration_us,
                                               const ScriptedWindowOptions& options) {
  std::vector<TimeInterval> busy;
  for (const sources::ScriptedEvent& event : events) busy.push_back({event.start_us, event.end_us});
  busy = Merged(std::move(busy));
  std::vector<TimeInterval> still;
  std::int64_t free_from_us = 0;  // the script starts with a hold, already settled
  for (const TimeInterval& interval : busy) {
    if (interval.start_us - free_from_us >= options.min_still_us) {
      still.push_back({free_from_us, interval.start_us});
    }
    free_from_us = interval.end_us + options.settle_us;
  }
  if (duration_us - free_from_us >= options.min_still_us)
    still.push_back({free_from_us, duration_us});
  return still;
}

std::vector<double> SpeedsMmS(std::span<const std::int64_t> timestamps_us,
                              std::span<const Eigen::Vector3d> positions_mm, IndexRange track) {
  std::vector<double> speeds(track.size(), 0.0);
  if (track.size() < 2) return speeds;
  for (std::size_t k = 0; k < track.size(); ++k) {
    const std::size_t a = track.begin + (k == 0 ? 0 : k - 1);
    const std::size_t b = track.begin + std::min(k + 1, track.size() - 1);
    const double dt_s = static_cast<double>(timestamps_us[b] - timestamps_us[a]) * 1e-6;
    speeds[k] = (positions_mm[b] - positions_mm[a]).norm() / dt_s;
  }
  return speeds;
}

EvaluationWindows DetectWindows(std::span<const std::int64_t> timestamps_us,
                                std::span<const Eigen::Vector3d> reference_mm,
                                std::span<const IndexRange> tracks,
                                const DetectionOptions& options) {
  EvaluationWindows windows;
  for (const IndexRange& track : tracks) {
    const std::vector<double> speeds = SpeedsMmS(timestamps_us, reference_mm, track);
    for (const IndexRange& run :
         RunsWhere(timestamps_us, speeds, track, options.min_still_us,
                   [&](double v) { return v < options.still_below_mm_s; })) {
      windows.still.push_back({timestamps_us[run.begin], timestamps_us[run.end - 1]});
    }
    std::vector<TimeInterval> moving;
    for (const IndexRange& run :
         RunsWhere(timestamps_us, speeds, track, options.min_moving_us,
                   [&](double v) { return v > options.moving_above_mm_s; })) {
      moving.push_back(
          {std::max(timestamps_us[track.begin], timestamps_us[run.begin] - options.pad_us),
           std::min(timestamps_us[track.end - 1], timestamps_us[run.end - 1] + options.pad_us)});
    }
    for (const TimeInterval& m : Merged(std::move(moving))) windows.moving.push_back(m);
  }
  return windows;
}

}  // namespace handpick::tools
