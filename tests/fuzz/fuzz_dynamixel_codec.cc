// Fuzz target: a fuzzed packet (either protocol, either kind, up to kMaxParams parameters, so
// byte stuffing of FF FF FD is exercised) must encode and decode back unchanged; the frame,
// split at a fuzzed point behind fuzzed garbage, goes through the stream decoder, which must
// deliver it when no garbage precedes it and never overrun its buffer.
#include <array>
#include <span>

#include "robot_server/hardware/dynamixel/stream_decoder.h"
#include "tests/fuzz/dynamixel_packet_checks.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

namespace dxl = handpick::hardware::dynamixel;
using handpick::fuzz::FuzzInput;

dxl::Packet TakePacket(FuzzInput& input) {
  dxl::Packet packet;
  packet.protocol = input.TakeBool() ? dxl::Protocol::kV2 : dxl::Protocol::kV1;
  packet.id = input.Take<std::uint8_t>();
  packet.instruction = input.Take<std::uint8_t>();
  packet.error = input.Take<std::uint8_t>();
  packet.Append(input.TakeBytes(dxl::kMaxParams));
  return packet;
}

// Feeds `garbage` and then `frame` in two pieces; counts the packets equal to `expected`.
int DecodeAfterGarbage(std::span<const std::uint8_t> garbage, std::span<const std::uint8_t> frame,
                       std::size_t split, dxl::PacketKind kind, const dxl::Packet& expected) {
  dxl::StreamDecoder decoder(kind, dxl::FilterFor(expected.protocol));
  int matches = 0;
  dxl::Packet packet;
  for (const auto piece : {garbage, frame.first(split), frame.subspan(split)}) {
    decoder.Feed(piece);
    for (dxl::DecodeEvent event; (event = decoder.Next(&packet)) != dxl::DecodeEvent::kNeedMore;) {
      HANDPICK_FUZZ_CHECK(decoder.buffered() <= 2 * dxl::kMaxFrameBytes, "buffer bound");
      if (event == dxl::DecodeEvent::kPacket && handpick::fuzz::SamePacket(packet, expected)) {
        ++matches;
      }
    }
  }
  return matches;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput input({data, size});
  const dxl::PacketKind kind =
      input.TakeBool() ? dxl::PacketKind::kStatus : dxl::PacketKind::kInstruction;
  dxl::Packet packet = TakePacket(input);
  handpick::fuzz::CheckRoundTrip(packet, kind);

  std::array<std::uint8_t, dxl::kMaxFrameBytes> frame{};
  const std::size_t frame_size = dxl::EncodeFrame(packet, kind, frame);
  if (frame_size == 0) return 0;
  if (kind == dxl::PacketKind::kStatus) packet.instruction = dxl::kStatus;
  if (kind == dxl::PacketKind::kInstruction) packet.error = 0;
  const std::size_t split = input.Take<std::uint16_t>() % (frame_size + 1);
  const std::span<const std::uint8_t> garbage = input.TakeRest();
  const int matches = DecodeAfterGarbage(garbage, {frame.data(), frame_size}, split, kind, packet);
  if (garbage.empty() && !handpick::fuzz::IsAmbiguousFrame(packet, kind)) {
    HANDPICK_FUZZ_CHECK(matches == 1, "a clean frame in two pieces is delivered exactly once");
  }
  return 0;
}
