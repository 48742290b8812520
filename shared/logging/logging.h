// One named spdlog logger per component, all writing to stderr, with one level switch.
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string_view>

namespace handpick::logging {

// Sets the level of every handpick logger, present and future ("trace", "debug", "info",
// "warn", "error", "critical", "off"). Throws std::invalid_argument for any other name.
void SetLevel(std::string_view level);

// The logger of `component` (for example "kinematics", "servo.bus"), created on first use.
std::shared_ptr<spdlog::logger> Get(std::string_view component);

// Lets a message through at most once per `interval`, so loops can log without flooding.
// Pure: the caller passes the time. Counts what it held back since the last message.
class LogThrottle {
 public:
  explicit LogThrottle(std::chrono::steady_clock::duration interval) : interval_(interval) {}

  // True when a message may be logged at `now`; then suppressed() tells how many were skipped.
  bool Allow(std::chrono::steady_clock::time_point now) {
    if (has_logged_ && now - last_ < interval_) {
      ++pending_;
      return false;
    }
    suppressed_ = pending_;
    pending_ = 0;
    last_ = now;
    has_logged_ = true;
    return true;
  }
  // Messages held back before the one just allowed.
  std::uint64_t suppressed() const { return suppressed_; }

 private:
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point last_{};
  bool has_logged_ = false;
  std::uint64_t pending_ = 0;
  std::uint64_t suppressed_ = 0;
};

}  // namespace handpick::logging
