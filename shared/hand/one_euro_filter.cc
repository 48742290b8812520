#include "shared/hand/one_euro_filter.h"

#include <cmath>
#include <numbers>

namespace handpick::hand {

double LowPassAlpha(double dt_s, double cutoff_hz) {
  const double time_constant_s = 1.0 / (2 * std::numbers::pi * cutoff_hz);
  return 1.0 / (1.0 + time_constant_s / dt_s);
}

Eigen::Vector3d OneEuroFilter::Step(std::int64_t /*timestamp_us*/, double dt_s,
                                    const Eigen::Vector3d& position_mm) {
  if (!has_state_ || dt_s <= 0) {
    has_state_ = true;
    filtered_mm_ = previous_input_mm_ = position_mm;
    filtered_speed_mm_s_.setZero();
    return filtered_mm_;
  }
  // The input's own speed (not the filter output's), so a steady ramp reads its true speed.
  const Eigen::Vector3d speed_mm_s = (position_mm - previous_input_mm_) / dt_s;
  previous_input_mm_ = position_mm;
  const double speed_alpha = LowPassAlpha(dt_s, params_.derivative_cutoff_hz);
  filtered_speed_mm_s_ += speed_alpha * (speed_mm_s - filtered_speed_mm_s_);
  for (int axis = 0; axis < 3; ++axis) {
    const double cutoff_hz =
        params_.min_cutoff_hz + params_.beta_per_mm * std::abs(filtered_speed_mm_s_[axis]);
    const double alpha = LowPassAlpha(dt_s, cutoff_hz);
    filtered_mm_[axis] += alpha * (position_mm[axis] - filtered_mm_[axis]);
  }
  return filtered_mm_;
}

}  // namespace handpick::hand
