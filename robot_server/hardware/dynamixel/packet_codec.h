// Encoding and decoding of single Dynamixel frames, both protocols, pure and allocation-free.
//
// Protocol 1.0: FF FF id len inst|err params… ~sum            (len = params + 2)
// Protocol 2.0: FF FF FD 00 id lenL lenH inst [err] params… crcL crcH
//               (len = stuffed body + 2; FF FF FD in the body is sent as FF FF FD FD)
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "robot_server/hardware/dynamixel/protocol.h"

namespace handpick::hardware::dynamixel {

// Writes `packet` as a frame of `kind` into `out`; returns the frame's size in bytes, or 0 when
// it does not fit (too many parameters for the protocol or for `out`, or the id 0xFF, which
// protocol 1.0 cannot carry).
std::size_t EncodeFrame(const Packet& packet, PacketKind kind, std::span<std::uint8_t> out);

// Which protocols a decoder accepts: a servo-side decoder on a mixed bus accepts both.
enum class ProtocolFilter : std::uint8_t { kV1, kV2, kBoth };
ProtocolFilter FilterFor(Protocol protocol);

enum class FrameOutcome : std::uint8_t {
  kPacket,       // a valid frame of the wanted kind was decoded into *out
  kNeedMore,     // the bytes start a frame that is not complete yet
  kSkip,         // leading bytes are no frame start (or a frame of the other kind): drop them
  kBadChecksum,  // a complete frame failed its checksum/CRC: drop its first byte and rescan
  kBadLength,    // a header with an impossible length or stuffing: drop its first byte
};

struct FrameResult {
  FrameOutcome outcome = FrameOutcome::kNeedMore;
  std::size_t consumed = 0;  // bytes of the input that this outcome uses up
};

// Looks for one frame at the start of `bytes`. Never reads past `bytes`; every outcome except
// kNeedMore consumes at least one byte, so a caller looping on it always makes progress.
FrameResult ParseFrame(std::span<const std::uint8_t> bytes, PacketKind kind, ProtocolFilter filter,
                       Packet* out);

}  // namespace handpick::hardware::dynamixel
