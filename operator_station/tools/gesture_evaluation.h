// Scores of the gesture detector: double taps against the scripted operator's labels, taps
// against the Leap service's keyTap reports of real recordings (a reference, not ground truth).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "operator_station/sources/scripted_plan.h"
#include "operator_station/tools/captured_stream.h"
#include "operator_station/tools/tap_injection.h"
#include "shared/hand/hand_pipeline.h"

namespace handpick::tools {

// A detected double tap matches a labelled one when it happens between the label's start and
// `late_us` after its completion; each label matches at most once.
struct DoubleTapMatching {
  std::int64_t late_us = 200'000;
};

struct DoubleTapScore {
  std::size_t labelled = 0;
  std::size_t detected = 0;          // labels with a matching detection
  std::size_t false_triggers = 0;    // detections matching no label
  std::vector<double> latencies_ms;  // detection − labelled completion, per matched label
  std::vector<bool> label_found;     // per labelled double tap, in order
  double max_frame_interval_ms = 0;  // of the stream, to compare the latency with
};

// Scores the pipeline outputs of a scripted stream against its labelled events.
DoubleTapScore ScoreDoubleTaps(std::span<const hand::HandPipelineOutput> outputs,
                               std::span<const sources::ScriptedEvent> events,
                               const DoubleTapMatching& matching = {});

// Adds `part` to `total` (counts summed, latencies appended, max interval kept).
void Accumulate(const DoubleTapScore& part, DoubleTapScore* total);

// Taps detected near the service's keyTaps, in both directions, within ±window_us.
struct TapAgreement {
  std::size_t service_taps = 0;
  std::size_t service_taps_matched = 0;  // with a detected tap within the window
  std::size_t detected_taps = 0;
  std::size_t detected_taps_matched = 0;  // with a service keyTap within the window
  std::size_t detected_double_taps = 0;
};
TapAgreement CompareWithServiceTaps(std::span<const hand::HandPipelineOutput> outputs,
                                    std::span<const std::int64_t> service_key_taps_us,
                                    std::int64_t window_us = 200'000);

// Injected double taps of one depth and duration on one recording, over several seeds.
struct InjectedTapScore {
  std::size_t injected = 0;
  std::size_t found = 0;              // injected double taps detected (ScoreDoubleTaps' match)
  std::size_t false_double_taps = 0;  // detected double taps matching no injected one
};

// One injected double tap the detector missed, and what may explain it.
struct MissedDoubleTap {
  std::uint64_t seed = 0;
  std::int64_t start_us = 0;     // the first tap's onset
  std::int64_t end_us = 0;       // the second tap's end
  std::vector<double> taps_ms;   // taps detected from 300 ms before to 300 ms after, ms
                                 // from the onset
  double own_range_mm = 0;       // the fingertip's own level range (untouched recording)
  double fastest_step_mm_s = 0;  // the copy's fastest frame-to-frame level step (a jump?)
};

// Runs a fresh pipeline of `base` over one tap-injected copy of `recording` per seed (the copy's
// double taps spaced the configured refractory time + 300 ms apart) and scores it; appends the
// missed double taps to `misses` when given.
InjectedTapScore ScoreInjectedTaps(const config::HandPipelineConfig& base,
                                   const CapturedStream& recording, TapInjection injection,
                                   const std::vector<std::uint64_t>& seeds,
                                   std::vector<MissedDoubleTap>* misses = nullptr);

// Adds `part` to `total`.
void Accumulate(const InjectedTapScore& part, InjectedTapScore* total);

// found / injected in percent (0 when nothing was injected).
double FoundPercent(const InjectedTapScore& score);

// The real-hand tap evaluation: every recording × depth × duration, one copy per seed, and the
// recordings untouched (hand motion alone).
struct TapEvaluationGrid {
  std::vector<double> depths_mm = {15, 20, 25};
  std::vector<double> durations_ms = {120, 170, 220};
  std::vector<std::uint64_t> seeds = {1, 2, 3};
};
struct TapEvaluation {
  struct Miss {
    std::string recording;
    std::string cell;
    MissedDoubleTap tap;
  };
  struct Row {
    std::string recording;
    std::vector<InjectedTapScore> cells;  // depth-major: depths_mm × durations_ms
    InjectedTapScore all;                 // the row's cells summed
    std::size_t untouched_double_taps = 0;
  };
  std::vector<std::string> cell_names;  // "15 mm, 120 ms", as the rows' cells
  std::vector<Row> rows;                // one per recording, in their order
  std::vector<InjectedTapScore> cells;  // each cell summed over the recordings
  InjectedTapScore all;
  std::size_t untouched_double_taps = 0;
  std::vector<Miss> misses;  // every missed double tap, by recording, cell and seed
};
TapEvaluation EvaluateInjectedTaps(const config::HandPipelineConfig& base,
                                   const std::vector<CapturedStream>& recordings,
                                   const TapEvaluationGrid& grid);

// Times of every event of `type` in `outputs`, µs.
std::vector<std::int64_t> EventTimes(std::span<const hand::HandPipelineOutput> outputs,
                                     hand::GestureType type);

}  // namespace handpick::tools
