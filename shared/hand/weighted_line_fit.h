// Locally weighted linear regression (seed Eqs. 23-26) for one evaluation time: accumulates
// Gaussian-weighted samples and returns the fitted line's value there. Shared by the causal
// filter and the centred offline smoother.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace handpick::hand {

// Eq. 24: the Gaussian weight of a sample `dt_s` away from the evaluation time.
double GaussianWeight(double dt_s, double tau_s);

class WeightedLineFit {
 public:
  // Adds a sample at `dt_s` relative to the evaluation time with weight `weight`.
  void Add(double dt_s, double weight, const Eigen::Vector3d& value);

  // The fitted line (per axis) at the evaluation time; the weighted mean when the samples do
  // not determine a slope (one sample, or all at one time); empty without weight.
  std::optional<Eigen::Vector3d> Value() const;

 private:
  double sum_w_ = 0;
  double sum_wt_ = 0;
  double sum_wtt_ = 0;
  Eigen::Vector3d sum_wy_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_wty_ = Eigen::Vector3d::Zero();
};

}  // namespace handpick::hand
