// Synthetic hand frames for the hand tests and benchmark: a palm-down right hand whose palm
// and index fingertip follow what each test scripts.
#pragma once

#include <cstdint>
#include <vector>

#include "shared/hand/hand_frame.h"

namespace handpick::hand::testing {

// A palm-down hand at `palm_mm` with the index fingertip `tip_dip_mm` below its rest pose
// (80 mm ahead of the palm, level with it).
inline HandState PalmDownHand(const Eigen::Vector3d& palm_mm, double tip_dip_mm = 0,
                              std::int32_t id = 7) {
  HandState hand;
  hand.id = id;
  hand.palm_position_mm = palm_mm;
  hand.palm_normal = Eigen::Vector3d(0, -1, 0);
  for (auto& finger : hand.fingers) finger.tip_position_mm = palm_mm + Eigen::Vector3d(0, 0, -80);
  hand.fingers[static_cast<std::size_t>(Finger::kIndex)].tip_position_mm =
      palm_mm + Eigen::Vector3d(0, -tip_dip_mm, -80);
  return hand;
}

inline HandFrame FrameAt(std::int64_t timestamp_us, std::optional<HandState> hand,
                         std::int64_t frame_id = 0) {
  HandFrame frame;
  frame.frame_id = frame_id;
  frame.timestamp_us = timestamp_us;
  frame.receive_time_us = timestamp_us;
  frame.hand = std::move(hand);
  return frame;
}

}  // namespace handpick::hand::testing
