// The seed's centred LWLR smoother (Eqs. 23-26): each sample replaced by a Gaussian-weighted
// line fitted over the samples before and after it. It needs future samples, so it is an
// offline reference (for lag and jitter evaluation), not a real-time filter.
#pragma once

#include <Eigen/Core>
#include <span>

#include "shared/hand/lwlr_filter.h"

namespace handpick::tools {

// Smooths `samples` (timestamps increasing) into `smoothed_mm` (same size): each output is the
// fit over the samples within `half_window_ms` of it, kernel width `tau_ms`. Returns false,
// leaving `smoothed_mm` unspecified, when the sizes differ or the timestamps do not increase.
bool SmoothLwlrCentered(std::span<const hand::TimedPosition> samples, double tau_ms,
                        double half_window_ms, std::span<Eigen::Vector3d> smoothed_mm);

}  // namespace handpick::tools
