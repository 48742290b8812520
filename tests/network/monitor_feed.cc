#include "tests/network/monitor_feed.h"

#include <signal.h>

#include "tests/network/namespace_launch.h"
#include "tests/support/system_launch.h"

namespace handpick::network_testing {

using namespace std::chrono_literals;
using nlohmann::json;

MonitorFeed::MonitorFeed(const std::string& ns, const std::string& topic,
                         const std::string& robot_id, const std::vector<std::string>& dds_args) {
  std::vector<std::string> args = {"echo", topic, "--json", "--robot-id", robot_id};
  args.insert(args.end(), dds_args.begin(), dds_args.end());
  monitor_ = StartInNamespace(ns, system_testing::MonitorProgram(), args);
  thread_ = std::thread(&MonitorFeed::Collect, this);
}

MonitorFeed::~MonitorFeed() {
  stop_ = true;
  monitor_->Signal(SIGTERM);
  thread_.join();
}

void MonitorFeed::Collect() {
  while (!stop_) {
    const std::optional<json> sample = system_testing::ReadJsonLine(*monitor_, 200ms);
    if (sample) {
      std::lock_guard lock(mutex_);
      samples_.push_back(*sample);
    } else if (monitor_->WaitForExit(0ms)) {
      return;  // the monitor ended (EOF): nothing more will come
    }
  }
}

std::vector<json> MonitorFeed::Samples() const {
  std::lock_guard lock(mutex_);
  return samples_;
}

std::size_t MonitorFeed::size() const {
  std::lock_guard lock(mutex_);
  return samples_.size();
}

std::optional<json> MonitorFeed::WaitFor(const Test& test, std::chrono::milliseconds timeout,
                                         std::size_t from) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    {
      std::lock_guard lock(mutex_);
      for (std::size_t i = from; i < samples_.size(); ++i) {
        if (test(samples_[i])) return samples_[i];
      }
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(10ms);
  }
}

}  // namespace handpick::network_testing
