// Releases timestamped frames at their recorded pace against the steady clock, or at once.
#pragma once

#include <chrono>
#include <cstdint>

namespace handpick::sources {

// The first frame after construction or Restart() is due immediately and anchors the
// source timeline to the steady clock; each later frame is due when as much steady time has
// passed as source time. Early frames are never released early; late ones at once.
class FramePacer {
 public:
  // `realtime` false: every frame is due at once.
  explicit FramePacer(bool realtime) : realtime_(realtime) {}

  // Sleeps until the frame stamped `timestamp_us` is due, but at most `timeout`. True when it
  // is due (release it), false when the timeout ran out first (keep it and ask again).
  bool WaitUntilDue(std::int64_t timestamp_us, std::chrono::microseconds timeout);

  // Forgets the anchor, so the next frame is due at once (loop restart, resume).
  void Restart() { anchored_ = false; }

  bool realtime() const { return realtime_; }

 private:
  bool realtime_;
  bool anchored_ = false;
  std::int64_t anchor_source_us_ = 0;
  std::chrono::steady_clock::time_point anchor_steady_{};
};

}  // namespace handpick::sources
