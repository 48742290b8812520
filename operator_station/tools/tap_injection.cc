#include "operator_station/tools/tap_injection.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

namespace handpick::tools {
namespace {

// The time span of one hand track: the same hand id, no gap over the limit.
struct HandTrack {
  std::int64_t start_us;
  std::int64_t end_us;
};

// One placed double tap: its two onsets.
struct PlacedDoubleTap {
  std::int64_t first_onset_us;
  std::int64_t second_onset_us;
};

std::int64_t MsToUs(double ms) { return static_cast<std::int64_t>(std::llround(ms * 1e3)); }

std::vector<HandTrack> HandTracks(const std::vector<hand::HandFrame>& frames,
                                  std::int64_t max_gap_us) {
  std::vector<HandTrack> tracks;
  std::optional<std::int32_t> id;  // empty after a frame without a hand
  for (const hand::HandFrame& frame : frames) {
    const std::optional<std::int32_t> previous_id = id;
    id = frame.hand ? std::optional(frame.hand->id) : std::nullopt;
    if (!frame.hand) continue;
    const bool continues =
        previous_id == id && frame.timestamp_us - tracks.back().end_us <= max_gap_us;
    if (continues) {
      tracks.back().end_us = frame.timestamp_us;
    } else {
      tracks.push_back({frame.timestamp_us, frame.timestamp_us});
    }
  }
  return tracks;
}

// Double taps placed track by track, each after the previous one's end plus the spacing.
std::vector<PlacedDoubleTap> PlaceDoubleTaps(const std::vector<HandTrack>& tracks,
                                             const TapInjection& injection) {
  std::mt19937_64 rng(injection.seed);
  std::uniform_real_distribution<double> jitter_ms(0, injection.max_start_jitter_ms);
  std::uniform_real_distribution<double> interval_ms(injection.min_interval_ms,
                                                     injection.max_interval_ms);
  std::vector<PlacedDoubleTap> placed;
  std::int64_t earliest_us = tracks.empty() ? 0 : tracks.front().start_us;
  for (const HandTrack& track : tracks) {
    std::int64_t cursor_us = std::max(earliest_us, track.start_us + MsToUs(injection.settle_ms));
    while (placed.size() < injection.double_taps) {
      const std::int64_t onset_us = cursor_us + MsToUs(jitter_ms(rng));
      const std::int64_t second_us = onset_us + MsToUs(interval_ms(rng));
      const std::int64_t end_us = second_us + MsToUs(injection.tap_duration_ms);
      if (end_us + MsToUs(injection.tail_ms) > track.end_us) break;
      placed.push_back({onset_us, second_us});
      cursor_us = earliest_us = end_us + MsToUs(injection.spacing_ms);
    }
  }
  return placed;
}

// d/dt of TapDipMm, mm/s.
double TapDipRateMmS(double t_ms, double depth_mm, double duration_ms) {
  if (t_ms <= 0 || t_ms >= duration_ms) return 0;
  return 1e3 * depth_mm * std::numbers::pi / duration_ms *
         std::sin(2 * std::numbers::pi * t_ms / duration_ms);
}

// Moves the index fingertip of `hand` by the dips of `taps` at `t_us`, along the palm normal.
void ApplyDips(const std::vector<PlacedDoubleTap>& taps, const TapInjection& injection,
               std::int64_t t_us, hand::HandState* hand) {
  const double normal_length = hand->palm_normal.norm();
  if (!std::isfinite(normal_length) || normal_length < 0.5) return;
  const Eigen::Vector3d normal = hand->palm_normal / normal_length;
  double dip_mm = 0, rate_mm_s = 0;
  for (const PlacedDoubleTap& tap : taps) {
    for (const std::int64_t onset_us : {tap.first_onset_us, tap.second_onset_us}) {
      const double t_ms = static_cast<double>(t_us - onset_us) * 1e-3;
      dip_mm += TapDipMm(t_ms, injection.depth_mm, injection.tap_duration_ms);
      rate_mm_s += TapDipRateMmS(t_ms, injection.depth_mm, injection.tap_duration_ms);
    }
  }
  hand::FingerState& index = hand->fingers[static_cast<std::size_t>(hand::Finger::kIndex)];
  index.tip_position_mm += dip_mm * normal;
  index.tip_velocity_mm_s += rate_mm_s * normal;
}

}  // namespace

double TapDipMm(double t_ms, double depth_mm, double duration_ms) {
  if (t_ms <= 0 || t_ms >= duration_ms) return 0;
  const double s = std::sin(std::numbers::pi * t_ms / duration_ms);
  return depth_mm * s * s;
}

InjectedCopy InjectDoubleTaps(const CapturedStream& recording, const TapInjection& injection) {
  const std::vector<PlacedDoubleTap> taps =
      PlaceDoubleTaps(HandTracks(recording.frames, MsToUs(injection.max_track_gap_ms)), injection);
  InjectedCopy copy;
  copy.frames = recording.frames;
  for (hand::HandFrame& frame : copy.frames) {
    if (frame.hand) ApplyDips(taps, injection, frame.timestamp_us, &*frame.hand);
  }
  for (const PlacedDoubleTap& tap : taps) {
    copy.labels.push_back({sources::ScriptedEventKind::kDoubleTap, tap.first_onset_us,
                           tap.second_onset_us + MsToUs(injection.tap_duration_ms), -1});
  }
  return copy;
}

}  // namespace handpick::tools
