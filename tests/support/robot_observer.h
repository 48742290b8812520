// An in-process DDS observer for system tests: records every robot's status, joint states,
// faults and harvest events on a background thread, so a test can ask what the robot did
// between two moments (wall-clock microseconds, the samples' own time base).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "handpick_robot.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/wire/sample_check.h"

namespace handpick::system_testing {

class RobotObserver {
 public:
  // Joins `domain` with the loopback test profile and starts recording at once.
  explicit RobotObserver(std::uint32_t domain);
  ~RobotObserver();
  RobotObserver(const RobotObserver&) = delete;
  RobotObserver& operator=(const RobotObserver&) = delete;

  using StatusTest = std::function<bool(const handpick_RobotStatus&)>;
  using FaultTest = std::function<bool(const handpick_Fault&)>;
  using HarvestTest = std::function<bool(const handpick_HarvestEvent&)>;

  // The first status of `robot_id` received from now on (or already the latest) that passes
  // `test`, or nullopt after `timeout`.
  std::optional<handpick_RobotStatus> WaitForStatus(const std::string& robot_id,
                                                    const StatusTest& test,
                                                    std::chrono::milliseconds timeout) const;
  // The first status of `robot_id` stamped at or after `since_us` that passes `test`, however
  // soon a newer one followed it.
  std::optional<handpick_RobotStatus> WaitForStatusSince(const std::string& robot_id,
                                                         std::int64_t since_us,
                                                         const StatusTest& test,
                                                         std::chrono::milliseconds timeout) const;
  // The first fault of `robot_id` raised at or after `since_us` that passes `test`.
  std::optional<handpick_Fault> WaitForFault(const std::string& robot_id, std::int64_t since_us,
                                             const FaultTest& test,
                                             std::chrono::milliseconds timeout) const;
  // The first harvest event of `robot_id` that passes `test`. Each topic's writer is matched on
  // its own, so an event published just before a fault may still arrive after it.
  std::optional<handpick_HarvestEvent> WaitForHarvestEvent(const std::string& robot_id,
                                                           const HarvestTest& test,
                                                           std::chrono::milliseconds timeout) const;
  // Waits until `count` joint states of `robot_id` stamped at or after `since_us` arrived.
  bool WaitForJointStates(const std::string& robot_id, std::int64_t since_us, std::size_t count,
                          std::chrono::milliseconds timeout) const;

  std::optional<handpick_RobotStatus> LatestStatus(const std::string& robot_id) const;
  std::vector<handpick_RobotStatus> Statuses(const std::string& robot_id) const;
  // Joint states of `robot_id` stamped in [from_us, to_us), in arrival order.
  std::vector<handpick_JointState> JointStates(const std::string& robot_id, std::int64_t from_us,
                                               std::int64_t to_us = INT64_MAX) const;
  std::vector<handpick_Fault> Faults(const std::string& robot_id, std::int64_t since_us) const;

 private:
  void Record();
  void TakeAll();
  std::optional<handpick_RobotStatus> WaitForStatusFrom(const std::string& robot_id,
                                                        std::size_t first, const StatusTest& test,
                                                        std::chrono::milliseconds timeout) const;
  // Polls `ready` (under the lock) every few milliseconds until it is true or `timeout`.
  bool PollUntil(const std::function<bool()>& ready, std::chrono::milliseconds timeout) const;
  // The first of `samples` (a member, read under the lock) of `robot_id` passing `test`.
  template <class T, class Test>
  std::optional<T> WaitForFirst(const std::vector<T>& samples, const std::string& robot_id,
                                const Test& test, std::chrono::milliseconds timeout) const;

  dds::Participant participant_;
  dds::Reader<handpick_RobotStatus> status_reader_;
  dds::Reader<handpick_JointState> joint_reader_;
  dds::Reader<handpick_Fault> fault_reader_;
  dds::Reader<handpick_HarvestEvent> harvest_reader_;

  mutable std::mutex mutex_;
  std::vector<handpick_RobotStatus> statuses_;
  std::vector<handpick_JointState> joint_states_;
  std::vector<handpick_Fault> faults_;
  std::vector<handpick_HarvestEvent> harvest_events_;
  wire::RefusedSamples refused_;  // samples CheckSample refuses (none from a real robot)

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace handpick::system_testing
