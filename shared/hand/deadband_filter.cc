#include "shared/hand/deadband_filter.h"

namespace handpick::hand {

DeadbandFilter::DeadbandFilter(const DeadbandParams& params)
    : half_size_mm_(params.size_mm.cwiseAbs() / 2) {}

Eigen::Vector3d DeadbandFilter::Step(std::int64_t /*timestamp_us*/, double /*dt_s*/,
                                     const Eigen::Vector3d& position_mm) {
  if (!held_mm_) {
    held_mm_ = position_mm;
    return *held_mm_;
  }
  // Keep the held point inside [input - half, input + half] on each axis.
  *held_mm_ = held_mm_->cwiseMax(position_mm - half_size_mm_).cwiseMin(position_mm + half_size_mm_);
  return *held_mm_;
}

}  // namespace handpick::hand
