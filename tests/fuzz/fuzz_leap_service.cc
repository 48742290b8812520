// Fuzz target: text as the messages of one connection to the Leap tracking service's
// WebSocket, one message per line, through LeapServiceReader (version announcement, device
// events, frames through the Leap JSON decoder); a fuzzed byte picks where the connection is
// reset, as the source does when the service restarts. Decoded frames hold only finite
// numbers; a device that is not attached does not stream; refusals say why.
#include <string_view>

#include "operator_station/sources/leap_service_reader.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/leap_frame_checks.h"

namespace {

using handpick::sources::LeapServiceReader;

void CheckMessage(const LeapServiceReader& reader, LeapServiceReader::Kind kind,
                  const handpick::hand::HandFrame& frame,
                  const handpick::sources::LeapServiceGestures& gestures) {
  switch (kind) {
    case LeapServiceReader::Kind::kFrame:
      handpick::fuzz::CheckDecodedLeapFrame(frame, gestures);
      return;
    case LeapServiceReader::Kind::kDevice:
      HANDPICK_FUZZ_CHECK(reader.device().attached || !reader.device().streaming,
                          "a detached device does not stream");
      return;
    case LeapServiceReader::Kind::kVersion:
      HANDPICK_FUZZ_CHECK(reader.service_version().size() <= 64, "service version is bounded");
      return;
    case LeapServiceReader::Kind::kMalformed:
    case LeapServiceReader::Kind::kUnsupported:
      HANDPICK_FUZZ_CHECK(!reader.error().empty(), "a refused message says why");
      return;
    case LeapServiceReader::Kind::kIgnored:
      return;
  }
  HANDPICK_FUZZ_CHECK(false, "a known message kind");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  handpick::fuzz::FuzzInput input({data, size});
  LeapServiceReader reader(handpick::fuzz::TakeHandPreference(input));
  const std::size_t reset_at = input.TakeIndex(16);  // 0: never
  std::string_view text = input.TakeRestAsText();
  handpick::hand::HandFrame frame;
  handpick::sources::LeapServiceGestures gestures;
  for (std::size_t message = 1; !text.empty(); ++message) {
    if (message == reset_at) reader.Reset();
    const std::size_t end = std::min(text.find('\n'), text.size());
    CheckMessage(reader, reader.Read(text.substr(0, end), &frame, &gestures), frame, gestures);
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return 0;
}
