#include "operator_station/tools/gesture_evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "operator_station/tools/hand_replay.h"

namespace handpick::tools {
namespace {

// Whether some time in `times_us` lies within `window_us` of `t_us`.
bool AnyNear(std::span<const std::int64_t> times_us, std::int64_t t_us, std::int64_t window_us) {
  return std::any_of(times_us.begin(), times_us.end(),
                     [&](std::int64_t s) { return std::llabs(s - t_us) <= window_us; });
}

double MaxFrameIntervalMs(std::span<const hand::HandPipelineOutput> outputs) {
  double max_ms = 0;
  for (std::size_t i = 1; i < outputs.size(); ++i) {
    max_ms = std::max(
        max_ms, static_cast<double>(outputs[i].timestamp_us - outputs[i - 1].timestamp_us) * 1e-3);
  }
  return max_ms;
}

}  // namespace

std::vector<std::int64_t> EventTimes(std::span<const hand::HandPipelineOutput> outputs,
                                     hand::GestureType type) {
  std::vector<std::int64_t> times;
  for (const hand::HandPipelineOutput& out : outputs) {
    if (out.events.Contains(type)) times.push_back(out.timestamp_us);
  }
  return times;
}

DoubleTapScore ScoreDoubleTaps(std::span<const hand::HandPipelineOutput> outputs,
                               std::span<const sources::ScriptedEvent> events,
                               const DoubleTapMatching& matching) {
  std::vector<const sources::ScriptedEvent*> labels;
  for (const sources::ScriptedEvent& e : events) {
    if (e.kind == sources::ScriptedEventKind::kDoubleTap) labels.push_back(&e);
  }
  DoubleTapScore score;
  score.labelled = labels.size();
  score.max_frame_interval_ms = MaxFrameIntervalMs(outputs);
  std::vector<bool>& used = score.label_found;
  used.assign(labels.size(), false);
  for (const std::int64_t t_us : EventTimes(outputs, hand::GestureType::kDoubleTap)) {
    bool matched = false;
    for (std::size_t k = 0; k < labels.size() && !matched; ++k) {
      if (used[k] || t_us < labels[k]->start_us || t_us > labels[k]->end_us + matching.late_us) {
        continue;
      }
      used[k] = matched = true;
      score.latencies_ms.push_back(static_cast<double>(t_us - labels[k]->end_us) * 1e-3);
    }
    if (matched) {
      ++score.detected;
    } else {
      ++score.false_triggers;
    }
  }
  return score;
}

void Accumulate(const DoubleTapScore& part, DoubleTapScore* total) {
  total->labelled += part.labelled;
  total->detected += part.detected;
  total->false_triggers += part.false_triggers;
  total->latencies_ms.insert(total->latencies_ms.end(), part.latencies_ms.begin(),
                             part.latencies_ms.end());
  total->max_frame_interval_ms = std::max(total->max_frame_interval_ms, part.max_frame_interval_ms);
}

namespace {

// The fastest frame-to-frame step of the fingertip's level within [start_us, end_us], mm/s.
double FastestLevelStepMmS(std::span<const hand::HandFrame> frames, std::int64_t start_us,
                           std::int64_t end_us) {
  double fastest_mm_s = 0;
  std::optional<double> previous_mm;
  std::int64_t previous_us = 0;
  for (const hand::HandFrame& frame : frames) {
    const std::optional<double> level =
        frame.hand ? hand::FingertipLevelMm(*frame.hand) : std::nullopt;
    if (level && previous_mm && frame.timestamp_us >= start_us && frame.timestamp_us <= end_us) {
      fastest_mm_s =
          std::max(fastest_mm_s, std::abs(*level - *previous_mm) * 1e6 /
                                     static_cast<double>(frame.timestamp_us - previous_us));
    }
    previous_mm = level;
    previous_us = frame.timestamp_us;
  }
  return fastest_mm_s;
}

// What the detector saw around a missed double tap, and the fingertip's own motion in it.
MissedDoubleTap DescribeMiss(const CapturedStream& recording, const InjectedCopy& copy,
                             std::span<const hand::HandPipelineOutput> outputs,
                             const sources::ScriptedEvent& label, std::uint64_t seed) {
  MissedDoubleTap miss{seed, label.start_us, label.end_us, {}, 0, 0};
  for (const std::int64_t t_us : EventTimes(outputs, hand::GestureType::kTap)) {
    if (t_us >= label.start_us - 300'000 && t_us <= label.end_us + 300'000) {
      miss.taps_ms.push_back(static_cast<double>(t_us - label.start_us) * 1e-3);
    }
  }
  std::optional<double> lowest, highest;
  for (const hand::HandFrame& frame : recording.frames) {
    const std::optional<double> level =
        frame.hand ? hand::FingertipLevelMm(*frame.hand) : std::nullopt;
    if (!level || frame.timestamp_us < label.start_us || frame.timestamp_us > label.end_us) {
      continue;
    }
    lowest = std::min(lowest.value_or(*level), *level);
    highest = std::max(highest.value_or(*level), *level);
  }
  if (lowest) miss.own_range_mm = *highest - *lowest;
  miss.fastest_step_mm_s = FastestLevelStepMmS(copy.frames, label.start_us, label.end_us);
  return miss;
}

}  // namespace

InjectedTapScore ScoreInjectedTaps(const config::HandPipelineConfig& base,
                                   const CapturedStream& recording, TapInjection injection,
                                   const std::vector<std::uint64_t>& seeds,
                                   std::vector<MissedDoubleTap>* misses) {
  injection.spacing_ms = base.gestures().refractory_ms() + 300;
  InjectedTapScore score;
  for (const std::uint64_t seed : seeds) {
    injection.seed = seed;
    const InjectedCopy copy = InjectDoubleTaps(recording, injection);
    const std::vector<hand::HandPipelineOutput> outputs = RunPipeline(base, copy.frames);
    const DoubleTapScore s = ScoreDoubleTaps(outputs, copy.labels);
    score.injected += s.labelled;
    score.found += s.detected;
    score.false_double_taps += s.false_triggers;
    for (std::size_t i = 0; misses != nullptr && i < copy.labels.size(); ++i) {
      if (!s.label_found[i])
        misses->push_back(DescribeMiss(recording, copy, outputs, copy.labels[i], seed));
    }
  }
  return score;
}

void Accumulate(const InjectedTapScore& part, InjectedTapScore* total) {
  total->injected += part.injected;
  total->found += part.found;
  total->false_double_taps += part.false_double_taps;
}

double FoundPercent(const InjectedTapScore& score) {
  return score.injected == 0
             ? 0
             : 100.0 * static_cast<double>(score.found) / static_cast<double>(score.injected);
}

TapEvaluation EvaluateInjectedTaps(const config::HandPipelineConfig& base,
                                   const std::vector<CapturedStream>& recordings,
                                   const TapEvaluationGrid& grid) {
  TapEvaluation evaluation;
  for (const double depth_mm : grid.depths_mm) {
    for (const double duration_ms : grid.durations_ms) {
      evaluation.cell_names.push_back(fmt::format("{:g} mm, {:g} ms", depth_mm, duration_ms));
    }
  }
  evaluation.cells.resize(evaluation.cell_names.size());
  for (const CapturedStream& r : recordings) {
    TapEvaluation::Row row{r.name, {}, {}, 0};
    for (const double depth_mm : grid.depths_mm) {
      for (const double duration_ms : grid.durations_ms) {
        TapInjection injection;
        injection.depth_mm = depth_mm;
        injection.tap_duration_ms = duration_ms;
        std::vector<MissedDoubleTap> misses;
        row.cells.push_back(ScoreInjectedTaps(base, r, injection, grid.seeds, &misses));
        for (MissedDoubleTap& miss : misses) {
          evaluation.misses.push_back(
              {r.name, evaluation.cell_names[row.cells.size() - 1], std::move(miss)});
        }
        Accumulate(row.cells.back(), &row.all);
        Accumulate(row.cells.back(), &evaluation.cells[row.cells.size() - 1]);
      }
    }
    row.untouched_double_taps =
        EventTimes(RunPipeline(base, r.frames), hand::GestureType::kDoubleTap).size();
    Accumulate(row.all, &evaluation.all);
    evaluation.untouched_double_taps += row.untouched_double_taps;
    evaluation.rows.push_back(std::move(row));
  }
  return evaluation;
}

TapAgreement CompareWithServiceTaps(std::span<const hand::HandPipelineOutput> outputs,
                                    std::span<const std::int64_t> service_key_taps_us,
                                    std::int64_t window_us) {
  const std::vector<std::int64_t> taps = EventTimes(outputs, hand::GestureType::kTap);
  TapAgreement agreement;
  agreement.service_taps = service_key_taps_us.size();
  agreement.detected_taps = taps.size();
  agreement.detected_double_taps = EventTimes(outputs, hand::GestureType::kDoubleTap).size();
  for (const std::int64_t s : service_key_taps_us) {
    if (AnyNear(taps, s, window_us)) ++agreement.service_taps_matched;
  }
  for (const std::int64_t t : taps) {
    if (AnyNear(service_key_taps_us, t, window_us)) ++agreement.detected_taps_matched;
  }
  return agreement;
}

}  // namespace handpick::tools
