// The seed's centred LWLR smoother (§2.7, Eqs. 23-26: "a segment of data before and after the
// center point") as it would run in real time, the baseline of the issue's filter target. Its
// value for a centre needs the samples up to half a window after it, so at frame time t the
// newest value it can give is the one centred on t - half_window: that delay is its real-time
// lag, on top of its own smoothing.
#pragma once

#include <Eigen/Core>
#include <span>

#include "shared/hand/lwlr_filter.h"

namespace handpick::tools {

// The previous evaluation's seed-like kernel (the seed gives no τ): τ 30 ms over the causal
// filter's 90 ms window, centred: ±45 ms, edge weight exp(-1.125) = 32 %, about 10 samples at
// 110 fps.
struct SeedCentredOptions {
  double tau_ms = 30;
  double half_window_ms = 45;
  // false: the offline smoother (each sample's own centred fit, using the future), to tell its
  // smoothing from the delay real time adds; not a real-time estimator.
  bool real_time = true;
};

// For every sample i of one hand track (timestamps increasing), the centred fit at
// max(t_i - half_window, t_0) over the samples within ±half_window of that centre and not
// after t_i (so it uses nothing a real-time system would not have at t_i; the first
// half-window of a track is centred on its first sample). Returns false, leaving
// `delayed_mm` unspecified, when the sizes differ or the timestamps do not increase.
bool SeedCentredRealTime(std::span<const hand::TimedPosition> samples,
                         const SeedCentredOptions& options, std::span<Eigen::Vector3d> delayed_mm);

}  // namespace handpick::tools
