// The Leap v2 tracking service's own gesture reports (keyTap, screenTap, circle, swipe) of one
// recorded frame: a reference to compare the application's tap detector against.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace handpick::sources {

enum class LeapGestureType : std::uint8_t { kUnknown, kKeyTap, kScreenTap, kCircle, kSwipe };
enum class LeapGestureState : std::uint8_t { kUnknown, kStart, kUpdate, kStop };

// One gesture report; a continuous gesture (circle, swipe) is reported in many frames under
// one id, a discrete one (keyTap, screenTap) once, with state kStop.
struct LeapServiceGesture {
  std::int32_t id = 0;
  LeapGestureType type = LeapGestureType::kUnknown;
  LeapGestureState state = LeapGestureState::kUnknown;
  std::int32_t hand_id = -1;                              // first of handIds, -1 when absent
  std::int32_t pointable_id = -1;                         // first of pointableIds, -1 when absent
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();  // position (taps) or center (circle)
  std::int64_t duration_us = 0;
};

// Every gesture report of one frame, fixed capacity so a frame copy does not allocate.
struct LeapServiceGestures {
  static constexpr std::size_t kCapacity = 8;
  std::int64_t frame_id = 0;
  std::int64_t timestamp_us = 0;
  std::array<LeapServiceGesture, kCapacity> items{};
  std::size_t count = 0;    // valid entries in items
  std::size_t dropped = 0;  // reports beyond kCapacity in this frame

  // Adds `gesture`, or counts it as dropped when full.
  void Add(const LeapServiceGesture& gesture) {
    if (count < kCapacity) {
      items[count++] = gesture;
    } else {
      ++dropped;
    }
  }
  void Clear() {
    count = 0;
    dropped = 0;
  }
};

// The JSON spelling of a gesture type ("keyTap", ...) and back.
constexpr std::string_view ToString(LeapGestureType type) {
  switch (type) {
    case LeapGestureType::kKeyTap:
      return "keyTap";
    case LeapGestureType::kScreenTap:
      return "screenTap";
    case LeapGestureType::kCircle:
      return "circle";
    case LeapGestureType::kSwipe:
      return "swipe";
    case LeapGestureType::kUnknown:
      break;
  }
  return "unknown";
}
constexpr LeapGestureType GestureTypeFromString(std::string_view name) {
  if (name == "keyTap") return LeapGestureType::kKeyTap;
  if (name == "screenTap") return LeapGestureType::kScreenTap;
  if (name == "circle") return LeapGestureType::kCircle;
  if (name == "swipe") return LeapGestureType::kSwipe;
  return LeapGestureType::kUnknown;
}

// The JSON spelling of a gesture state ("start", "update", "stop") and back.
constexpr std::string_view ToString(LeapGestureState state) {
  switch (state) {
    case LeapGestureState::kStart:
      return "start";
    case LeapGestureState::kUpdate:
      return "update";
    case LeapGestureState::kStop:
      return "stop";
    case LeapGestureState::kUnknown:
      break;
  }
  return "unknown";
}
constexpr LeapGestureState GestureStateFromString(std::string_view name) {
  if (name == "start") return LeapGestureState::kStart;
  if (name == "update") return LeapGestureState::kUpdate;
  if (name == "stop") return LeapGestureState::kStop;
  return LeapGestureState::kUnknown;
}

}  // namespace handpick::sources
