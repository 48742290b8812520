// Fuzz target: arbitrary bytes from the servo bus through ParseStatus (the stream decoder of
// both protocols, resynchronisation, checksums, byte stuffing). Every packet it reports must
// be well-formed and survive a re-encode; the counts must be possible for the input size.
#include <span>

#include "robot_server/hardware/dynamixel/stream_decoder.h"
#include "tests/fuzz/dynamixel_packet_checks.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"

namespace dxl = handpick::hardware::dynamixel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  handpick::fuzz::FuzzInput input({data, size});
  constexpr dxl::ProtocolFilter kFilters[] = {dxl::ProtocolFilter::kBoth, dxl::ProtocolFilter::kV1,
                                              dxl::ProtocolFilter::kV2};
  const dxl::ProtocolFilter filter = kFilters[input.TakeIndex(3)];
  const std::span<const std::uint8_t> bus_bytes = input.TakeRest();
  const dxl::ParseSummary summary = dxl::ParseStatus(
      bus_bytes,
      [filter](const dxl::Packet& packet) {
        HANDPICK_FUZZ_CHECK(
            filter != dxl::ProtocolFilter::kV1 || packet.protocol == dxl::Protocol::kV1,
            "protocol 1.0 filter yields 1.0 packets only");
        HANDPICK_FUZZ_CHECK(
            filter != dxl::ProtocolFilter::kV2 || packet.protocol == dxl::Protocol::kV2,
            "protocol 2.0 filter yields 2.0 packets only");
        handpick::fuzz::CheckRoundTrip(packet, dxl::PacketKind::kStatus);
      },
      filter);
  // The shortest status frame is 6 bytes (1.0: FF FF id 02 err sum).
  constexpr std::size_t kMinStatusFrame = 6;
  HANDPICK_FUZZ_CHECK(summary.packets * kMinStatusFrame <= bus_bytes.size(),
                      "no more packets than the bytes can hold");
  HANDPICK_FUZZ_CHECK(summary.corrupt_frames <= bus_bytes.size(),
                      "at most one corrupt frame per byte");
  return 0;
}
