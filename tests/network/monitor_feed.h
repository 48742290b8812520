// One `handpick-monitor echo TOPIC --json` running in a namespace, its JSON lines collected on
// a background thread, so a test can ask what the robot published and when.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child_process.h"

namespace handpick::network_testing {

class MonitorFeed {
 public:
  using Test = std::function<bool(const nlohmann::json&)>;

  // Starts the monitor on `topic` for `robot_id` in `ns` with `dds_args` (WifiDdsArgs).
  MonitorFeed(const std::string& ns, const std::string& topic, const std::string& robot_id,
              const std::vector<std::string>& dds_args);
  ~MonitorFeed();
  MonitorFeed(const MonitorFeed&) = delete;
  MonitorFeed& operator=(const MonitorFeed&) = delete;

  // Every sample received so far, in arrival order.
  std::vector<nlohmann::json> Samples() const;
  std::size_t size() const;
  // The first sample at index >= `from` that passes `test`, waiting up to `timeout`.
  std::optional<nlohmann::json> WaitFor(const Test& test, std::chrono::milliseconds timeout,
                                        std::size_t from = 0) const;

 private:
  void Collect();

  std::unique_ptr<handpick::testing::ChildProcess> monitor_;
  mutable std::mutex mutex_;
  std::vector<nlohmann::json> samples_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace handpick::network_testing
