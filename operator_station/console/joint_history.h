// The last minute of per-joint position, temperature and load, sampled at a fixed period from
// the joint-state stream, for the console's plots. Storage is reserved at construction.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "handpick_robot.h"

namespace handpick::console {

// One plot point: the arm joints' feedback at `time_us` (wall clock).
struct JointPoint {
  std::int64_t time_us = 0;
  std::array<double, handpick_JOINT_COUNT> position_rad{};
  std::array<double, handpick_JOINT_COUNT> temperature_c{};
  std::array<double, handpick_JOINT_COUNT> load_fraction{};
};

class JointHistory {
 public:
  // Keeps `window_us` of points, at most one per `period_us`.
  JointHistory(std::int64_t window_us, std::int64_t period_us);

  // Records `state` when a period has passed since the last point; true when it did.
  bool Add(const handpick_JointState& state);
  // Points newer than `since_us`, oldest first, at most `limit`.
  std::vector<JointPoint> Since(std::int64_t since_us, std::size_t limit) const;
  // Every point still inside the window ending at the newest point, oldest first.
  std::vector<JointPoint> All() const;
  std::size_t size() const { return size_; }

 private:
  const JointPoint& At(std::size_t age) const;  // 0 = newest

  std::int64_t window_us_;
  std::int64_t period_us_;
  std::vector<JointPoint> ring_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

// {"t": ms since the epoch, "position_rad": [...], "temperature_c": [...], "load": [...]}.
nlohmann::json ToJson(const JointPoint& point);

}  // namespace handpick::console
