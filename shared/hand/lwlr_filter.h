// Causal LWLR smoother: the seed's locally weighted linear regression (Eqs. 23-26) fitted
// over a window of past samples and evaluated at the newest sample's time, so it adds no
// look-ahead delay. Variable frame rates are handled because the kernel is over time.
#pragma once

#include <cstddef>

#include "shared/hand/position_filter.h"
#include "shared/hand/ring_buffer.h"

namespace handpick::hand {

struct LwlrParams {
  double tau_ms = 30;            // Gaussian kernel width (Eq. 24)
  double window_ms = 90;         // samples older than this are left out
  std::size_t max_samples = 32;  // window capacity, allocated at construction
};

// A timestamped position, the element of the LWLR window.
struct TimedPosition {
  std::int64_t timestamp_us = 0;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
};

class LwlrFilter final : public PositionFilter {
 public:
  explicit LwlrFilter(const LwlrParams& params);

 protected:
  Eigen::Vector3d Step(std::int64_t timestamp_us, double dt_s,
                       const Eigen::Vector3d& position_mm) override;
  void ResetState() override { window_.Clear(); }

 private:
  double tau_s_;
  std::int64_t window_us_;
  RingBuffer<TimedPosition> window_;
};

}  // namespace handpick::hand
