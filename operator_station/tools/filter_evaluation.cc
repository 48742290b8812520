#include "operator_station/tools/filter_evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "operator_station/tools/filter_metrics.h"
#include "operator_station/tools/hand_replay.h"
#include "operator_station/tools/lwlr_centered.h"

namespace handpick::tools {
namespace {

constexpr double kLocalMeanHalfWindowS = 0.05;  // jitter: deviation from the ±50 ms mean
constexpr std::size_t kMinLagSamples = 10;
constexpr std::size_t kMinStillSamples = 5;

std::vector<std::int64_t> Timestamps(const CapturedStream& stream) {
  std::vector<std::int64_t> t;
  t.reserve(stream.frames.size());
  for (const hand::HandFrame& frame : stream.frames) t.push_back(frame.timestamp_us);
  return t;
}

// The filtered palm of every frame (zero where the pipeline had no hand).
std::vector<Eigen::Vector3d> FilteredPalms(std::span<const hand::HandPipelineOutput> outputs) {
  std::vector<Eigen::Vector3d> palms(outputs.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].filtered_palm_mm) palms[i] = *outputs[i].filtered_palm_mm;
  }
  return palms;
}

// The hand tracks of `stream` as the unfiltered pipeline of `base` sees them.
std::vector<IndexRange> RawHandTracks(const config::HandPipelineConfig& base,
                                      const CapturedStream& stream) {
  config::HandPipelineConfig raw = base;
  raw.mutable_filters()->set_order("");
  return HandTracks(RunPipeline(raw, stream.frames));
}

// The raw palm of every frame of `track` (all of them have a hand).
std::vector<hand::TimedPosition> RawPalmSamples(const CapturedStream& stream, IndexRange track) {
  std::vector<hand::TimedPosition> samples;
  samples.reserve(track.size());
  for (std::size_t i = track.begin; i < track.end; ++i) {
    samples.push_back({stream.frames[i].timestamp_us, stream.frames[i].hand->palm_position_mm});
  }
  return samples;
}

// Sums over every stream of one configuration, turned into a FilterScore at the end.
struct ScoreSums {
  double local_sq = 0, step_sq = 0;
  std::size_t local_n = 0, step_n = 0;
  double lag_weighted_ms_s = 0, lag_weight_s = 0;
  std::size_t lag_windows = 0;
  std::vector<double> overshoots_mm;
};

void AddStill(const EvaluationCase& c, std::span<const Eigen::Vector3d> filtered,
              std::span<const IndexRange> tracks, ScoreSums* sums) {
  const double rate_hz = c.stream->nominal_frame_rate_hz;
  const auto half =
      static_cast<std::size_t>(std::max(1.0, std::round(kLocalMeanHalfWindowS * rate_hz)));
  for (const IndexRange& track : tracks) {
    for (const TimeInterval& still : c.windows.still) {
      const IndexRange r = FramesWithin(c.timestamps_us, track, still);
      if (r.size() < kMinStillSamples) continue;
      const auto samples = filtered.subspan(r.begin, r.size());
      const double local = *RmsDeviationFromLocalMeanMm(samples, half);
      const double step = *RmsStepMm(samples);
      sums->local_sq += local * local * static_cast<double>(r.size());
      sums->local_n += r.size();
      sums->step_sq += step * step * static_cast<double>(r.size() - 1);
      sums->step_n += r.size() - 1;
    }
  }
}

void AddLag(const EvaluationCase& c, std::span<const Eigen::Vector3d> filtered,
            std::span<const IndexRange> tracks, ScoreSums* sums) {
  const std::span<const std::int64_t> t(c.timestamps_us);
  const std::span<const Eigen::Vector3d> reference(c.reference_mm);
  for (const IndexRange& track : tracks) {
    for (const TimeInterval& moving : c.windows.moving) {
      const IndexRange r = FramesWithin(t, track, moving);
      if (r.size() < kMinLagSamples) continue;
      const auto lag =
          EstimateLagMs(t.subspan(r.begin, r.size()), reference.subspan(r.begin, r.size()),
                        filtered.subspan(r.begin, r.size()));
      if (!lag) continue;
      const double weight_s = static_cast<double>(t[r.end - 1] - t[r.begin]) * 1e-6;
      sums->lag_weighted_ms_s += *lag * weight_s;
      sums->lag_weight_s += weight_s;
      ++sums->lag_windows;
    }
  }
}

// Overshoot of each reach, over the frames of the track holding the reach's end.
void AddOvershoot(const EvaluationCase& c, std::span<const Eigen::Vector3d> filtered,
                  std::span<const IndexRange> tracks, ScoreSums* sums) {
  for (const Reach& reach : c.windows.reaches) {
    for (const IndexRange& track : tracks) {
      const IndexRange r = FramesWithin(c.timestamps_us, track, reach.window);
      if (r.size() < kMinLagSamples || c.timestamps_us[r.end - 1] < reach.window.end_us - 50'000) {
        continue;
      }
      const auto overshoot =
          OvershootMm(filtered.subspan(r.begin, r.size()), reach.from_mm, reach.to_mm);
      if (overshoot) sums->overshoots_mm.push_back(*overshoot);
    }
  }
}

FilterScore ToScore(const ScoreSums& sums) {
  FilterScore score;
  if (sums.local_n > 0)
    score.jitter_local_mm = std::sqrt(sums.local_sq / static_cast<double>(sums.local_n));
  if (sums.step_n > 0)
    score.jitter_step_mm = std::sqrt(sums.step_sq / static_cast<double>(sums.step_n));
  score.still_frames = sums.local_n;
  if (sums.lag_weight_s > 0) score.lag_ms = sums.lag_weighted_ms_s / sums.lag_weight_s;
  score.lag_windows = sums.lag_windows;
  if (!sums.overshoots_mm.empty()) {
    double total = 0;
    for (double o : sums.overshoots_mm) total += o;
    score.overshoot_mean_mm = total / static_cast<double>(sums.overshoots_mm.size());
    score.overshoot_max_mm =
        *std::max_element(sums.overshoots_mm.begin(), sums.overshoots_mm.end());
  }
  return score;
}

// The labelled events plus a kReach for every movement of the truth palm no label covers (the
// script's final move back home is not labelled), so it is neither "still" nor left unscored.
std::vector<sources::ScriptedEvent> WithUnlabelledMoves(const CapturedStream& stream,
                                                        std::span<const std::int64_t> t_us) {
  std::vector<sources::ScriptedEvent> events = stream.events;
  const auto labelled = [&](std::int64_t a, std::int64_t b) {
    return std::any_of(stream.events.begin(), stream.events.end(), [&](const auto& e) {
      return e.kind == sources::ScriptedEventKind::kReach && e.start_us <= b && a <= e.end_us;
    });
  };
  std::size_t i = 1;
  while (i < stream.truth.size()) {
    const auto moved = [&](std::size_t k) {
      return stream.truth[k].palm_position_mm != stream.truth[k - 1].palm_position_mm;
    };
    if (!moved(i)) {
      ++i;
      continue;
    }
    const std::size_t begin = i - 1;
    while (i < stream.truth.size() && moved(i)) ++i;
    if (!labelled(t_us[begin], t_us[i - 1])) {
      events.push_back({sources::ScriptedEventKind::kReach, t_us[begin], t_us[i - 1], -1});
    }
  }
  return events;
}

}  // namespace

EvaluationCase ScriptedCase(const CapturedStream& stream, const ScriptedWindowOptions& options) {
  EvaluationCase c;
  c.stream = &stream;
  c.timestamps_us = Timestamps(stream);
  for (const sources::ScriptedTruth& truth : stream.truth)
    c.reference_mm.push_back(truth.palm_position_mm);
  const auto truth_at = [&](std::int64_t t_us) {
    const auto it = std::lower_bound(c.timestamps_us.begin(), c.timestamps_us.end(), t_us);
    const auto i = static_cast<std::size_t>(std::min<std::ptrdiff_t>(
        it - c.timestamps_us.begin(), static_cast<std::ptrdiff_t>(c.timestamps_us.size()) - 1));
    return c.reference_mm[i];
  };
  const std::int64_t duration_us = c.timestamps_us.empty() ? 0 : c.timestamps_us.back();
  c.windows =
      ScriptedWindows(WithUnlabelledMoves(stream, c.timestamps_us), duration_us, options, truth_at);
  return c;
}

EvaluationCase RecordingCase(const CapturedStream& stream, const config::HandPipelineConfig& base,
                             const ReferenceOptions& reference, const DetectionOptions& detection) {
  EvaluationCase c;
  c.stream = &stream;
  c.timestamps_us = Timestamps(stream);
  c.reference_mm.assign(stream.frames.size(), Eigen::Vector3d::Zero());
  const std::vector<IndexRange> tracks = RawHandTracks(base, stream);
  for (const IndexRange& track : tracks) {
    SmoothLwlrCentered(RawPalmSamples(stream, track), reference.tau_ms, reference.half_window_ms,
                       std::span(c.reference_mm).subspan(track.begin, track.size()));
  }
  c.windows = DetectWindows(c.timestamps_us, c.reference_mm, tracks, detection);
  return c;
}

PalmEstimator ChainEstimator(const config::HandPipelineConfig& base,
                             const config::FilterChainConfig& filters) {
  config::HandPipelineConfig pipeline = base;
  *pipeline.mutable_filters() = filters;
  return [pipeline](const CapturedStream& stream) {
    const std::vector<hand::HandPipelineOutput> outputs = RunPipeline(pipeline, stream.frames);
    return EstimatedPalms{HandTracks(outputs), FilteredPalms(outputs)};
  };
}

PalmEstimator SeedCentredEstimator(const config::HandPipelineConfig& base,
                                   const SeedCentredOptions& options) {
  return [base, options](const CapturedStream& stream) {
    EstimatedPalms estimated{
        RawHandTracks(base, stream),
        std::vector<Eigen::Vector3d>(stream.frames.size(), Eigen::Vector3d::Zero())};
    for (const IndexRange& track : estimated.tracks) {
      const auto samples = RawPalmSamples(stream, track);
      const auto out = std::span(estimated.palms_mm).subspan(track.begin, track.size());
      if (options.real_time) {
        SeedCentredRealTime(samples, options, out);
      } else {
        SmoothLwlrCentered(samples, options.tau_ms, options.half_window_ms, out);
      }
    }
    return estimated;
  };
}

FilterScore ScoreEstimator(const PalmEstimator& estimate, std::span<const EvaluationCase> cases) {
  ScoreSums sums;
  for (const EvaluationCase& c : cases) {
    const EstimatedPalms estimated = estimate(*c.stream);
    AddStill(c, estimated.palms_mm, estimated.tracks, &sums);
    AddLag(c, estimated.palms_mm, estimated.tracks, &sums);
    AddOvershoot(c, estimated.palms_mm, estimated.tracks, &sums);
  }
  return ToScore(sums);
}

FilterScore ScoreFilters(const config::HandPipelineConfig& base,
                         const config::FilterChainConfig& filters,
                         std::span<const EvaluationCase> cases) {
  return ScoreEstimator(ChainEstimator(base, filters), cases);
}

config::FilterChainConfig WithOrder(const config::FilterChainConfig& defaults,
                                    const std::string& order) {
  config::FilterChainConfig filters = defaults;
  filters.set_order(order);
  return filters;
}

std::vector<FilterVariant> StandardFilterVariants(const config::HandPipelineConfig& base) {
  const config::FilterChainConfig& defaults = base.filters();
  const auto chain = [&](const std::string& order) {
    return ChainEstimator(base, WithOrder(defaults, order));
  };
  const SeedCentredOptions seed;
  return {
      {"raw (no filter)", chain("")},
      {"speed gate only", chain("speed_gate")},
      {"deadband only", chain("deadband")},
      {fmt::format("seed LWLR centred, in real time (output for t − {:g} ms)", seed.half_window_ms),
       SeedCentredEstimator(base, seed)},
      {"seed LWLR centred, offline (not real time: its smoothing without the delay)",
       SeedCentredEstimator(base, {seed.tau_ms, seed.half_window_ms, false})},
      {"LWLR causal (handpick's real-time form)", chain("lwlr")},
      {"LWLR + deadband (seed chain)", chain("lwlr,deadband")},
      {"One Euro", chain("one_euro")},
      {"One Euro + deadband", chain("one_euro,deadband")},
      {fmt::format("**shipped default `{}`**", defaults.order()), ChainEstimator(base, defaults)},
  };
}

}  // namespace handpick::tools
