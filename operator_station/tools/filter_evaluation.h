// Scores of a real-time palm estimator (a filter chain, or the seed's centred LWLR delayed by
// its half window) over captured streams: jitter while the hand holds still, lag behind a
// reference while it moves, overshoot at the end of scripted reaches.
// The reference is the scripted operator's ground truth, or for real recordings the seed's
// centred LWLR smoother over the raw palm (it sees the future, so it does not lag).
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "operator_station/tools/captured_stream.h"
#include "operator_station/tools/evaluation_windows.h"
#include "operator_station/tools/seed_centred_real_time.h"

namespace handpick::tools {

// One stream prepared for scoring: the reference palm of every frame and the windows.
struct EvaluationCase {
  const CapturedStream* stream = nullptr;
  std::vector<std::int64_t> timestamps_us;
  std::vector<Eigen::Vector3d> reference_mm;
  EvaluationWindows windows;
};

// The centred LWLR reference of a recording (kernel width and half window, ms).
struct ReferenceOptions {
  double tau_ms = 25;
  double half_window_ms = 75;
};

// A scripted capture: reference = truth palm, windows from the script's labels.
EvaluationCase ScriptedCase(const CapturedStream& stream,
                            const ScriptedWindowOptions& options = {});

// A recording: reference = centred LWLR of the raw palm on each hand track (tracks as the
// unfiltered pipeline of `base` sees them), windows detected from the reference's speed.
EvaluationCase RecordingCase(const CapturedStream& stream, const config::HandPipelineConfig& base,
                             const ReferenceOptions& reference = {},
                             const DetectionOptions& detection = {});

struct FilterScore {
  std::optional<double> jitter_local_mm;  // RMS deviation from the ±50 ms local mean, still
  std::optional<double> jitter_step_mm;   // RMS frame-to-frame step, still
  std::size_t still_frames = 0;
  std::optional<double> lag_ms;  // EstimateLagMs per moving window, duration-weighted mean
  std::size_t lag_windows = 0;
  std::optional<double> overshoot_mean_mm;  // scripted reaches only
  std::optional<double> overshoot_max_mm;
};

// What a real-time palm estimator produced over one stream: its palm at every frame (zero
// where it had none) and the hand tracks it ran through (no scored window crosses one).
struct EstimatedPalms {
  std::vector<IndexRange> tracks;
  std::vector<Eigen::Vector3d> palms_mm;
};

// A real-time palm estimator run over a captured stream.
using PalmEstimator = std::function<EstimatedPalms(const CapturedStream&)>;

// The pipeline `base` with its filters replaced by `filters`.
PalmEstimator ChainEstimator(const config::HandPipelineConfig& base,
                             const config::FilterChainConfig& filters);

// The seed's centred LWLR run in real time (SeedCentredRealTime; or offline when
// options.real_time is false) over the raw palm of each hand track, the tracks as the
// unfiltered pipeline of `base` sees them.
PalmEstimator SeedCentredEstimator(const config::HandPipelineConfig& base,
                                   const SeedCentredOptions& options = {});

// `estimate` scored over `cases` together.
FilterScore ScoreEstimator(const PalmEstimator& estimate, std::span<const EvaluationCase> cases);

// ScoreEstimator of ChainEstimator(base, filters).
FilterScore ScoreFilters(const config::HandPipelineConfig& base,
                         const config::FilterChainConfig& filters,
                         std::span<const EvaluationCase> cases);

// A named row of the comparison table.
struct FilterVariant {
  std::string name;
  PalmEstimator estimate;
};

// `defaults` with the stage order replaced.
config::FilterChainConfig WithOrder(const config::FilterChainConfig& defaults,
                                    const std::string& order);

// The table's rows, with the parameters of `base.filters()`: raw, speed gate, deadband, the
// seed's centred LWLR in real time, the causal LWLR, LWLR + deadband, One Euro (+ deadband),
// and the shipped default chain.
std::vector<FilterVariant> StandardFilterVariants(const config::HandPipelineConfig& base);

}  // namespace handpick::tools
