// What the fuzz targets that decode Leap JSON (recording lines, the service's WebSocket
// messages) share: the hand preference drawn from the input, the invariants of a decoded frame.
#pragma once

#include <cmath>

#include "operator_station/sources/hand_selection.h"
#include "operator_station/sources/leap_service_gestures.h"
#include "shared/hand/hand_frame.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"

namespace handpick::fuzz {

// One of the three hand preferences, from the next input byte.
inline sources::HandPreference TakeHandPreference(FuzzInput& input) {
  constexpr sources::HandPreference kPreferences[] = {sources::HandPreference::kPreferRight,
                                                      sources::HandPreference::kPreferLeft,
                                                      sources::HandPreference::kFirst};
  return kPreferences[input.TakeIndex(3)];
}

// Only finite numbers, the gestures within capacity and belonging to the frame.
inline void CheckDecodedLeapFrame(const hand::HandFrame& frame,
                                  const sources::LeapServiceGestures& gestures) {
  HANDPICK_FUZZ_CHECK(gestures.count <= gestures.items.size(), "gesture count within capacity");
  HANDPICK_FUZZ_CHECK(gestures.frame_id == frame.frame_id, "gestures belong to the frame");
  if (!frame.hand) return;
  const auto& hand = *frame.hand;
  HANDPICK_FUZZ_CHECK(hand.palm_position_mm.allFinite() && hand.palm_velocity_mm_s.allFinite() &&
                          hand.palm_normal.allFinite() && hand.direction.allFinite(),
                      "decoded palm vectors are finite");
  HANDPICK_FUZZ_CHECK(std::isfinite(hand.grab_strength) && std::isfinite(hand.pinch_strength) &&
                          std::isfinite(hand.confidence),
                      "decoded strengths are finite");
  for (const auto& finger : hand.fingers) {
    HANDPICK_FUZZ_CHECK(finger.tip_position_mm.allFinite() && finger.tip_velocity_mm_s.allFinite(),
                        "decoded fingertips are finite");
  }
}

}  // namespace handpick::fuzz
