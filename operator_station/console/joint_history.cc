#include "operator_station/console/joint_history.h"

#include <algorithm>

namespace handpick::console {

JointHistory::JointHistory(std::int64_t window_us, std::int64_t period_us)
    : window_us_(window_us),
      period_us_(std::max<std::int64_t>(period_us, 1)),
      ring_(static_cast<std::size_t>(window_us / std::max<std::int64_t>(period_us, 1)) + 1) {}

bool JointHistory::Add(const handpick_JointState& state) {
  if (size_ > 0 && state.time_us < At(0).time_us + period_us_) return false;
  JointPoint& point = ring_[next_];
  point.time_us = state.time_us;
  for (std::size_t j = 0; j < handpick_JOINT_COUNT; ++j) {
    point.position_rad[j] = state.joints[j].position_rad;
    point.temperature_c[j] = state.joints[j].temperature_c;
    point.load_fraction[j] = state.joints[j].load_fraction;
  }
  next_ = (next_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
  return true;
}

const JointPoint& JointHistory::At(std::size_t age) const {
  return ring_[(next_ + ring_.size() - 1 - age) % ring_.size()];
}

std::vector<JointPoint> JointHistory::Since(std::int64_t since_us, std::size_t limit) const {
  std::vector<JointPoint> points;
  if (size_ == 0) return points;
  const std::int64_t oldest_us = At(0).time_us - window_us_;
  for (std::size_t age = 0; age < size_ && points.size() < limit; ++age) {
    const JointPoint& point = At(age);
    if (point.time_us <= since_us || point.time_us < oldest_us) break;
    points.push_back(point);
  }
  std::reverse(points.begin(), points.end());
  return points;
}

std::vector<JointPoint> JointHistory::All() const { return Since(INT64_MIN, ring_.size()); }

nlohmann::json ToJson(const JointPoint& point) {
  return {{"t", static_cast<double>(point.time_us) / 1000.0},
          {"position_rad", point.position_rad},
          {"temperature_c", point.temperature_c},
          {"load", point.load_fraction}};
}

}  // namespace handpick::console
