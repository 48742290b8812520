// Gesture events and the fixed-capacity list of them one frame produces.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace handpick::hand {

enum class GestureType : std::uint8_t {
  kTap,        // one index-finger tap completed
  kDoubleTap,  // a second tap completed soon enough after the first (the seed's "double click")
  kPinch,      // pinch strength crossed the pinch-on level
  kHarvestTrigger,  // the configured harvest gesture happened: start the one-button harvest
};

// Readable name of a gesture, for logs and displays.
const char* ToString(GestureType type);

struct GestureEvent {
  GestureType type = GestureType::kTap;
  std::int64_t timestamp_us = 0;  // the frame in which the gesture completed
};

// The events of one frame; at most one of each type can happen per frame, so the capacity is
// never exceeded in practice, and an overflow is counted rather than allocated.
class GestureEvents {
 public:
  static constexpr std::size_t kCapacity = 8;

  void Push(GestureType type, std::int64_t timestamp_us) {
    if (size_ == kCapacity) {
      ++dropped_;
      return;
    }
    events_[size_++] = {type, timestamp_us};
  }
  void Clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t dropped() const { return dropped_; }
  const GestureEvent& operator[](std::size_t i) const { return events_[i]; }
  const GestureEvent* begin() const { return events_.data(); }
  const GestureEvent* end() const { return events_.data() + size_; }
  // True when an event of `type` is in the list.
  bool Contains(GestureType type) const {
    for (const GestureEvent& event : *this) {
      if (event.type == type) return true;
    }
    return false;
  }

 private:
  std::array<GestureEvent, kCapacity> events_{};
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace handpick::hand
