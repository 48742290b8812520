#include "shared/hand/weighted_line_fit.h"

#include <cmath>

namespace handpick::hand {

double GaussianWeight(double dt_s, double tau_s) {
  return std::exp(-(dt_s * dt_s) / (2 * tau_s * tau_s));
}

void WeightedLineFit::Add(double dt_s, double weight, const Eigen::Vector3d& value) {
  sum_w_ += weight;
  sum_wt_ += weight * dt_s;
  sum_wtt_ += weight * dt_s * dt_s;
  sum_wy_ += weight * value;
  sum_wty_ += (weight * dt_s) * value;
}

std::optional<Eigen::Vector3d> WeightedLineFit::Value() const {
  if (!(sum_w_ > 0)) return std::nullopt;
  // Normal equations of Eq. 23 for y = a + b t; the value at t = 0 is the intercept a.
  const double determinant = sum_w_ * sum_wtt_ - sum_wt_ * sum_wt_;
  // Relative test: the weighted variance of the times is below rounding noise.
  if (determinant <= 1e-12 * sum_w_ * sum_wtt_ || sum_wtt_ <= 0) return sum_wy_ / sum_w_;
  return (sum_wtt_ * sum_wy_ - sum_wt_ * sum_wty_) / determinant;
}

}  // namespace handpick::hand
