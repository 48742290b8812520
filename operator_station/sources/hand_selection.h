// Which of several tracked hands is the operator's, shared by every device-like source.
#pragma once

#include <cstddef>
#include <optional>

#include "shared/hand/hand_frame.h"

namespace handpick::sources {

// The rule for picking the operator's hand (config::HandPreference without UNSPECIFIED).
enum class HandPreference { kPreferRight, kPreferLeft, kFirst };

// The index of the operator's hand among `count` tracked hands, where `side_at(i)` gives the
// chirality of hand i; nullopt when there is no hand. A preferred side that is absent falls
// back to the first hand, so a single hand is always followed.
template <typename SideAt>
std::optional<std::size_t> SelectHand(HandPreference preference, std::size_t count,
                                      SideAt side_at) {
  if (count == 0) return std::nullopt;
  if (preference == HandPreference::kFirst) return 0;
  const hand::HandSide wanted =
      preference == HandPreference::kPreferLeft ? hand::HandSide::kLeft : hand::HandSide::kRight;
  for (std::size_t i = 0; i < count; ++i) {
    if (side_at(i) == wanted) return i;
  }
  return 0;
}

}  // namespace handpick::sources
