// Fuzz target: text as a Leap v2 recording, one line at a time through the frame decoder
// (JSON parsing, hand selection, finger and gesture reports, timeVisible repair). A decoded
// frame must hold only finite numbers and fingers of the selected hand.
#include <cmath>
#include <string_view>

#include "operator_station/sources/leap_json_decoder.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using handpick::sources::LeapJsonDecoder;

void CheckFrame(const handpick::hand::HandFrame& frame,
                const handpick::sources::LeapServiceGestures& gestures) {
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  handpick::fuzz::FuzzInput input({data, size});
  constexpr handpick::sources::HandPreference kPreferences[] = {
      handpick::sources::HandPreference::kPreferRight,
      handpick::sources::HandPreference::kPreferLeft, handpick::sources::HandPreference::kFirst};
  LeapJsonDecoder decoder(kPreferences[input.TakeIndex(3)]);
  std::string_view text = input.TakeRestAsText();
  handpick::hand::HandFrame frame;
  handpick::sources::LeapServiceGestures gestures;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const auto result = decoder.Decode(text.substr(0, end), &frame, &gestures);
    if (result == LeapJsonDecoder::Result::kFrame) CheckFrame(frame, gestures);
    if (result == LeapJsonDecoder::Result::kMalformed) {
      HANDPICK_FUZZ_CHECK(!decoder.error().empty(), "a refused line says why");
    }
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return 0;
}
