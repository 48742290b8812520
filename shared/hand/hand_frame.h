// The hand-frame model every hand source produces and the hand pipeline consumes.
// Units: millimetres, mm/s, microseconds; Leap frame (right-handed, origin at the device's
// top centre, x right, y up, z toward the user).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>

namespace handpick::hand {

enum class HandSide : std::uint8_t { kLeft, kRight };

// Finger index in HandState::fingers, Leap order.
enum class Finger : std::uint8_t { kThumb = 0, kIndex = 1, kMiddle = 2, kRing = 3, kPinky = 4 };
inline constexpr std::size_t kFingerCount = 5;

struct FingerState {
  Eigen::Vector3d tip_position_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_velocity_mm_s = Eigen::Vector3d::Zero();
  bool extended = false;
};

// One tracked hand in one frame.
struct HandState {
  std::int32_t id = 0;                 // the tracker's id; changes when the hand is lost
  HandSide side = HandSide::kRight;
  Eigen::Vector3d palm_position_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d palm_velocity_mm_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d palm_normal = Eigen::Vector3d(0, -1, 0);   // unit vector out of the palm
  Eigen::Vector3d direction = Eigen::Vector3d(0, 0, -1);     // unit vector palm → fingers
  double grab_strength = 0;            // 0 open … 1 fist
  double pinch_strength = 0;           // 0 apart … 1 thumb touching a finger
  double confidence = 1;               // tracker's confidence 0 … 1
  std::int64_t visible_time_us = 0;    // how long this hand id has been tracked
  std::array<FingerState, kFingerCount> fingers{};

  const FingerState& finger(Finger f) const { return fingers[static_cast<std::size_t>(f)]; }
};

// One frame from a hand source. A frame without a hand is explicit (`hand` empty): a hand
// that disappears means "no hand", never the last position repeated.
struct HandFrame {
  std::int64_t frame_id = 0;
  std::int64_t timestamp_us = 0;     // source clock (device or recording)
  std::int64_t receive_time_us = 0;  // station's steady clock when the frame was taken in
  std::optional<HandState> hand;     // the operator's hand, if one is tracked
};

}  // namespace handpick::hand
