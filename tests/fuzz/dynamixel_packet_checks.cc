#include "tests/fuzz/dynamixel_packet_checks.h"

#include <algorithm>
#include <array>

#include "robot_server/hardware/dynamixel/packet_codec.h"
#include "tests/fuzz/fuzz_check.h"

namespace handpick::fuzz {

namespace dxl = hardware::dynamixel;

bool SamePacket(const dxl::Packet& a, const dxl::Packet& b) {
  return a.protocol == b.protocol && a.id == b.id && a.instruction == b.instruction &&
         a.error == b.error && std::ranges::equal(a.parameters(), b.parameters());
}

bool IsAmbiguousFrame(const dxl::Packet& packet, dxl::PacketKind kind) {
  return (packet.protocol == dxl::Protocol::kV1 && kind == dxl::PacketKind::kStatus &&
          packet.id == dxl::kBroadcastId) ||
         (packet.protocol == dxl::Protocol::kV2 && kind == dxl::PacketKind::kInstruction &&
          packet.instruction == dxl::kStatus);
}

void CheckRoundTrip(const dxl::Packet& packet, dxl::PacketKind kind) {
  HANDPICK_FUZZ_CHECK(packet.param_count <= dxl::kMaxParams, "decoded parameter count in range");
  std::array<std::uint8_t, dxl::kMaxFrameBytes> frame{};
  const std::size_t size = dxl::EncodeFrame(packet, kind, frame);
  // Protocol 1.0 has a one-byte length and no id 0xFF: such packets are refused, never
  // truncated or sent undecodable.
  const bool fits =
      packet.protocol == dxl::Protocol::kV2 || (packet.param_count + 2 <= 255 && packet.id != 0xFF);
  HANDPICK_FUZZ_CHECK((size > 0) == fits, "encoder refuses exactly the packets that do not fit");
  if (size == 0) return;
  dxl::Packet decoded;
  const std::span<const std::uint8_t> bytes(frame.data(), size);
  const dxl::FrameResult result =
      dxl::ParseFrame(bytes, kind, dxl::FilterFor(packet.protocol), &decoded);
  if (IsAmbiguousFrame(packet, kind)) {
    HANDPICK_FUZZ_CHECK(result.outcome == dxl::FrameOutcome::kSkip && result.consumed == size,
                        "ambiguous frame skipped whole");
    return;
  }
  HANDPICK_FUZZ_CHECK(result.outcome == dxl::FrameOutcome::kPacket, "encoded frame decodes");
  HANDPICK_FUZZ_CHECK(result.consumed == size, "decoder consumes exactly the encoded frame");
  dxl::Packet expected = packet;
  if (kind == dxl::PacketKind::kStatus) expected.instruction = dxl::kStatus;
  if (kind == dxl::PacketKind::kInstruction) expected.error = 0;
  HANDPICK_FUZZ_CHECK(SamePacket(decoded, expected), "decoded packet equals the encoded one");
}

}  // namespace handpick::fuzz
