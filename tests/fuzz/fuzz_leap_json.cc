// Fuzz target: text as a Leap v2 recording, one line at a time through the frame decoder
// (JSON parsing, hand selection, finger and gesture reports, timeVisible repair). A decoded
// frame must hold only finite numbers and fingers of the selected hand.
#include <string_view>

#include "operator_station/sources/leap_json_decoder.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/leap_frame_checks.h"

namespace {
using handpick::sources::LeapJsonDecoder;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  handpick::fuzz::FuzzInput input({data, size});
  LeapJsonDecoder decoder(handpick::fuzz::TakeHandPreference(input));
  std::string_view text = input.TakeRestAsText();
  handpick::hand::HandFrame frame;
  handpick::sources::LeapServiceGestures gestures;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const auto result = decoder.Decode(text.substr(0, end), &frame, &gestures);
    if (result == LeapJsonDecoder::Result::kFrame)
      handpick::fuzz::CheckDecodedLeapFrame(frame, gestures);
    if (result == LeapJsonDecoder::Result::kMalformed) {
      HANDPICK_FUZZ_CHECK(!decoder.error().empty(), "a refused line says why");
    }
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return 0;
}
