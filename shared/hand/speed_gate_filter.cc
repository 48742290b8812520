#include "shared/hand/speed_gate_filter.h"

namespace handpick::hand {

Eigen::Vector3d SpeedGateFilter::Step(std::int64_t timestamp_us, double /*dt_s*/,
                                      const Eigen::Vector3d& position_mm) {
  started_segment_ = false;
  if (!has_accepted_) return Accept(timestamp_us, position_mm);
  // Measured from the last accepted sample, so a fast but real movement that was rejected once
  // is accepted on a later frame when its average speed since then is within the limit.
  const double since_accepted_s = static_cast<double>(timestamp_us - accepted_timestamp_us_) * 1e-6;
  const double speed_mm_s = (position_mm - accepted_mm_).norm() / since_accepted_s;
  if (speed_mm_s <= params_.max_speed_mm_s) return Accept(timestamp_us, position_mm);
  if (consecutive_rejections_ < params_.max_rejected_frames) {
    ++consecutive_rejections_;
    ++rejected_too_fast_;
    return accepted_mm_;
  }
  ++relocations_;
  started_segment_ = true;
  return Accept(timestamp_us, position_mm);
}

Eigen::Vector3d SpeedGateFilter::Accept(std::int64_t timestamp_us,
                                        const Eigen::Vector3d& position_mm) {
  has_accepted_ = true;
  accepted_timestamp_us_ = timestamp_us;
  accepted_mm_ = position_mm;
  consecutive_rejections_ = 0;
  return accepted_mm_;
}

void SpeedGateFilter::ResetState() {
  has_accepted_ = false;
  consecutive_rejections_ = 0;
  started_segment_ = false;
}

}  // namespace handpick::hand
