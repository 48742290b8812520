// What the console shows of a hand frame beyond its raw fields: which hand it is and how many
// fingers are extended, estimated from the fingertips, the palm position and its normal
// (HandFrameSample carries neither). Pure functions.
#pragma once

#include <string_view>

#include "handpick_operator.h"

namespace handpick::console {

// A fingertip farther than this from the palm centre counts as extended, millimetres
// (thumb: kThumbExtendedMm); a curled finger's tip lies within about 50 mm of the palm.
inline constexpr double kFingerExtendedMm = 70.0;
inline constexpr double kThumbExtendedMm = 55.0;

// Extended fingers 0..5 of a present hand; 0 without one.
int CountExtendedFingers(const handpick_HandFrameSample& sample);
// "left", "right", or "unknown" (no hand, or the thumb lies on the hand's axis): the thumb
// sits on the side of normal × (palm → middle fingertip) for a left hand.
std::string_view EstimateHandSide(const handpick_HandFrameSample& sample);

}  // namespace handpick::console
