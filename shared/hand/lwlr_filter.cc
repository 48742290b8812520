#include "shared/hand/lwlr_filter.h"

#include <algorithm>

#include "shared/hand/weighted_line_fit.h"

namespace handpick::hand {

LwlrFilter::LwlrFilter(const LwlrParams& params)
    : tau_s_(params.tau_ms * 1e-3),
      window_us_(static_cast<std::int64_t>(params.window_ms * 1e3)),
      window_(std::max<std::size_t>(params.max_samples, 2)) {}

Eigen::Vector3d LwlrFilter::Step(std::int64_t timestamp_us, double /*dt_s*/,
                                 const Eigen::Vector3d& position_mm) {
  window_.Push({timestamp_us, position_mm});
  WeightedLineFit fit;
  for (std::size_t i = 0; i < window_.size(); ++i) {
    const TimedPosition& sample = window_[i];
    const std::int64_t age_us = timestamp_us - sample.timestamp_us;
    if (age_us > window_us_) continue;
    const double dt_s = -static_cast<double>(age_us) * 1e-6;
    fit.Add(dt_s, GaussianWeight(dt_s, tau_s_), sample.position_mm);
  }
  // The newest sample always has weight 1, so the fit has a value.
  return fit.Value().value_or(position_mm);
}

}  // namespace handpick::hand
