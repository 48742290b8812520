#include "operator_station/sources/frame_pacer.h"

#include <thread>

namespace handpick::sources {

bool FramePacer::WaitUntilDue(std::int64_t timestamp_us, std::chrono::microseconds timeout) {
  if (!realtime_) return true;
  const auto now = std::chrono::steady_clock::now();
  if (!anchored_) {
    anchored_ = true;
    anchor_source_us_ = timestamp_us;
    anchor_steady_ = now;
    return true;
  }
  const auto due = anchor_steady_ + std::chrono::microseconds(timestamp_us - anchor_source_us_);
  if (due <= now) return true;
  if (due - now > timeout) {
    std::this_thread::sleep_for(timeout);
    return false;
  }
  std::this_thread::sleep_until(due);
  return true;
}

}  // namespace handpick::sources
