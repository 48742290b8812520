// Index-finger double taps added to a real recording by a tap model independent of the
// detector: the fingertip dips along the palm normal with a smooth (sin²) profile and returns.
// The labels are scripted double-tap events, so ScoreDoubleTaps scores the copy. Deterministic
// for a seed.
#pragma once

#include <cstdint>
#include <vector>

#include "operator_station/sources/scripted_plan.h"
#include "operator_station/tools/captured_stream.h"

namespace handpick::tools {

struct TapInjection {
  double depth_mm = 20;              // how far the fingertip dips along the palm normal
  double tap_duration_ms = 170;      // down and back up, one tap
  double min_interval_ms = 250;      // onset of the first tap to onset of the second ...
  double max_interval_ms = 340;      // ... drawn uniformly in [min, max]
  std::uint32_t double_taps = 3;     // at most this many per copy (fewer if they do not fit)
  double spacing_ms = 1300;          // from one double tap's end to the next one's start
  double settle_ms = 250;            // tracking before the first tap of a hand track
  double tail_ms = 100;              // tracking needed after a double tap's end
  double max_track_gap_ms = 100;     // a longer gap between hand frames ends a track
  double max_start_jitter_ms = 300;  // random extra delay before each double tap
  std::uint64_t seed = 1;
};

struct InjectedCopy {
  std::vector<hand::HandFrame> frames;
  std::vector<sources::ScriptedEvent> labels;  // kDoubleTap, first onset to second end
};

// The index fingertip's dip of one tap at `t_ms` after its onset (0 outside the tap).
double TapDipMm(double t_ms, double depth_mm, double duration_ms);

// A copy of `recording` with up to `injection.double_taps` double taps placed inside hand
// tracks (never across a hand loss, a new hand id or a gap), each `spacing_ms` after the last.
InjectedCopy InjectDoubleTaps(const CapturedStream& recording, const TapInjection& injection);

}  // namespace handpick::tools
