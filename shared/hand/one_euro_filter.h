// The One Euro filter (Casiez, Roussel, Vogel, CHI 2012), per axis: an exponential low-pass
// whose cutoff rises with the (low-passed) speed, fc = min_cutoff + beta * |speed|, so it
// removes jitter when the hand is slow and lags little when it is fast. The smoothing factor
// is computed from each frame's own interval, so variable frame rates are handled.
#pragma once

#include "shared/hand/position_filter.h"

namespace handpick::hand {

struct OneEuroParams {
  double min_cutoff_hz = 1.0;         // cutoff at rest
  double beta_per_mm = 0.02;          // cutoff increase per mm/s of speed
  double derivative_cutoff_hz = 1.0;  // cutoff of the speed estimate
};

// Smoothing factor of a first-order low-pass with cutoff `cutoff_hz` over `dt_s`.
double LowPassAlpha(double dt_s, double cutoff_hz);

class OneEuroFilter final : public PositionFilter {
 public:
  explicit OneEuroFilter(const OneEuroParams& params) : params_(params) {}

 protected:
  Eigen::Vector3d Step(std::int64_t timestamp_us, double dt_s,
                       const Eigen::Vector3d& position_mm) override;
  void ResetState() override { has_state_ = false; }

 private:
  OneEuroParams params_;
  bool has_state_ = false;
  Eigen::Vector3d previous_input_mm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d filtered_mm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d filtered_speed_mm_s_ = Eigen::Vector3d::Zero();
};

}  // namespace handpick::hand
