// An in-process DDS observer of one robot for the security tests, joined with any flags (e.g.
// the monitor identity): records the robot's statuses and joint states on a background thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "handpick_robot.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"

namespace handpick::security_testing {

class SecureRobotWatch {
 public:
  // Joins with `flags` (throws DdsError) and records `flags.robot_id` at once.
  explicit SecureRobotWatch(const dds::DdsFlags& flags);
  ~SecureRobotWatch();
  SecureRobotWatch(const SecureRobotWatch&) = delete;
  SecureRobotWatch& operator=(const SecureRobotWatch&) = delete;

  using StatusTest = std::function<bool(const handpick_RobotStatus&)>;
  // The first recorded status passing `test`, waiting up to `timeout`.
  std::optional<handpick_RobotStatus> WaitForStatus(const StatusTest& test,
                                                    std::chrono::milliseconds timeout) const;
  // Joint states stamped at or after `since_us` (wall clock, µs), in arrival order.
  std::vector<handpick_JointState> JointStatesSince(std::int64_t since_us) const;
  // Statuses stamped at or after `since_us`.
  std::vector<handpick_RobotStatus> StatusesSince(std::int64_t since_us) const;

 private:
  void Record();

  dds::Participant participant_;
  dds::Reader<handpick_RobotStatus> status_reader_;
  dds::Reader<handpick_JointState> joint_reader_;
  mutable std::mutex mutex_;
  std::vector<handpick_RobotStatus> statuses_;
  std::vector<handpick_JointState> joint_states_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Largest change (rad) of any joint's goal between the first and any later state.
double MaxGoalChange(const std::vector<handpick_JointState>& states);

}  // namespace handpick::security_testing
