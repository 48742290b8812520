#include "robot_server/hardware/dynamixel/packet_codec.h"

#include "robot_server/hardware/dynamixel/checksum.h"

namespace handpick::hardware::dynamixel {
namespace {

constexpr std::size_t kV1HeaderBytes = 4;  // FF FF id len
constexpr std::size_t kV2HeaderBytes = 7;  // FF FF FD 00 id lenL lenH

// Tracks the FF FF FD pattern over body bytes; after it, 2.0 inserts (and removes) one FD.
class StuffTracker {
 public:
  // Feeds one body byte; true when this byte completed FF FF FD.
  bool Complete(std::uint8_t byte) {
    if (byte == 0xFF) {
      run_ = run_ >= 1 ? 2 : 1;
      return false;
    }
    const bool done = (run_ == 2 && byte == 0xFD);
    run_ = 0;
    return done;
  }

 private:
  int run_ = 0;  // trailing 0xFF bytes seen, saturating at 2
};

// Body of a frame as bytes before stuffing: instruction or error byte(s) then parameters.
std::size_t WriteBody(const Packet& packet, PacketKind kind, std::uint8_t* out) {
  std::size_t n = 0;
  if (kind == PacketKind::kInstruction) {
    out[n++] = packet.instruction;
  } else {
    if (packet.protocol == Protocol::kV2) out[n++] = kStatus;
    out[n++] = packet.error;
  }
  for (std::uint8_t byte : packet.parameters()) out[n++] = byte;
  return n;
}

std::size_t EncodeV1(const Packet& packet, PacketKind kind, std::span<std::uint8_t> out) {
  const std::size_t length = packet.param_count + 2;
  const std::size_t total = kV1HeaderBytes + length;
  // 0xFF is no 1.0 id: FF FF FF reads as a header that starts one byte later, so such a frame
  // could never be decoded by a servo or by this code.
  if (length > 255 || total > out.size() || packet.id == 0xFF) return 0;
  out[0] = 0xFF;
  out[1] = 0xFF;
  out[2] = packet.id;
  out[3] = static_cast<std::uint8_t>(length);
  WriteBody(packet, kind, out.data() + 4);
  out[total - 1] = Checksum1(out.subspan(2, total - 3));
  return total;
}

std::size_t EncodeV2(const Packet& packet, PacketKind kind, std::span<std::uint8_t> out) {
  std::array<std::uint8_t, kMaxParams + 2> body{};
  const std::size_t body_size = WriteBody(packet, kind, body.data());
  std::size_t n = kV2HeaderBytes;
  StuffTracker stuffing;
  for (std::size_t i = 0; i < body_size; ++i) {
    if (n + 3 > out.size()) return 0;
    out[n++] = body[i];
    if (stuffing.Complete(body[i])) out[n++] = 0xFD;
  }
  if (n + 2 > out.size()) return 0;
  const std::size_t length = n - kV2HeaderBytes + 2;
  const std::uint8_t header[] = {0xFF,
                                 0xFF,
                                 0xFD,
                                 0x00,
                                 packet.id,
                                 static_cast<std::uint8_t>(length),
                                 static_cast<std::uint8_t>(length >> 8)};
  for (std::size_t i = 0; i < kV2HeaderBytes; ++i) out[i] = header[i];
  WriteLe(Crc16(out.first(n)), 2, out.data() + n);
  return n + 2;
}

// Splits a frame body (unstuffed) into instruction / error / parameters of `out`.
bool FillPacket(std::span<const std::uint8_t> body, PacketKind kind, Protocol protocol,
                Packet* out) {
  std::size_t pos = 0;
  if (kind == PacketKind::kInstruction) {
    out->instruction = body[pos++];
    out->error = 0;
  } else {
    if (protocol == Protocol::kV2) ++pos;  // the 0x55 status instruction, checked by caller
    if (pos >= body.size()) return false;
    out->instruction = kStatus;
    out->error = body[pos++];
  }
  if (body.size() - pos > kMaxParams) return false;
  out->protocol = protocol;
  out->param_count = static_cast<std::uint16_t>(body.size() - pos);
  for (std::size_t i = 0; i < out->param_count; ++i) out->params[i] = body[pos + i];
  return true;
}

FrameResult ParseV1(std::span<const std::uint8_t> bytes, PacketKind kind, Packet* out) {
  if (bytes.size() < kV1HeaderBytes) return {FrameOutcome::kNeedMore, 0};
  const std::size_t length = bytes[3];
  if (length < 2) return {FrameOutcome::kBadLength, 1};
  const std::size_t total = kV1HeaderBytes + length;
  if (bytes.size() < total) return {FrameOutcome::kNeedMore, 0};
  if (Checksum1(bytes.subspan(2, total - 3)) != bytes[total - 1]) {
    return {FrameOutcome::kBadChecksum, 1};
  }
  // A 1.0 status and instruction look alike; an instruction id is never the reply of a
  // broadcast, so only the kind asked for decides how the byte after the length is read.
  if (kind == PacketKind::kStatus && bytes[2] == kBroadcastId) return {FrameOutcome::kSkip, total};
  out->id = bytes[2];
  FillPacket(bytes.subspan(4, length - 1), kind, Protocol::kV1, out);
  return {FrameOutcome::kPacket, total};
}

FrameResult ParseV2(std::span<const std::uint8_t> bytes, PacketKind kind, Packet* out) {
  if (bytes.size() < kV2HeaderBytes) return {FrameOutcome::kNeedMore, 0};
  const std::size_t length = bytes[5] | (static_cast<std::size_t>(bytes[6]) << 8);
  const std::size_t min_length = kind == PacketKind::kStatus ? 4 : 3;
  if (length < min_length || kV2HeaderBytes + length > kMaxFrameBytes) {
    return {FrameOutcome::kBadLength, 1};
  }
  const std::size_t total = kV2HeaderBytes + length;
  if (bytes.size() < total) return {FrameOutcome::kNeedMore, 0};
  if (Crc16(bytes.first(total - 2)) != ReadLe(bytes.subspan(total - 2), 2)) {
    return {FrameOutcome::kBadChecksum, 1};
  }
  const bool is_status = bytes[7] == kStatus;
  if (is_status != (kind == PacketKind::kStatus)) return {FrameOutcome::kSkip, total};
  std::array<std::uint8_t, kMaxFrameBytes> body{};
  std::size_t body_size = 0;
  StuffTracker stuffing;
  for (std::size_t i = kV2HeaderBytes; i < total - 2; ++i) {
    body[body_size++] = bytes[i];
    if (!stuffing.Complete(bytes[i])) continue;
    if (i + 1 >= total - 2 || bytes[i + 1] != 0xFD) return {FrameOutcome::kBadLength, 1};
    ++i;  // drop the stuffed FD
  }
  out->id = bytes[4];
  if (!FillPacket({body.data(), body_size}, kind, Protocol::kV2, out)) {
    return {FrameOutcome::kBadLength, 1};
  }
  return {FrameOutcome::kPacket, total};
}

// Bytes before the first position where a frame header (FF FF) could begin.
std::size_t LeadingGarbage(std::span<const std::uint8_t> bytes) {
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i] != 0xFF) continue;
    if (i + 1 == bytes.size() || bytes[i + 1] == 0xFF) return i;
  }
  return bytes.size();
}

}  // namespace

std::size_t EncodeFrame(const Packet& packet, PacketKind kind, std::span<std::uint8_t> out) {
  return packet.protocol == Protocol::kV1 ? EncodeV1(packet, kind, out)
                                          : EncodeV2(packet, kind, out);
}

ProtocolFilter FilterFor(Protocol protocol) {
  return protocol == Protocol::kV1 ? ProtocolFilter::kV1 : ProtocolFilter::kV2;
}

FrameResult ParseFrame(std::span<const std::uint8_t> bytes, PacketKind kind, ProtocolFilter filter,
                       Packet* out) {
  const std::size_t garbage = LeadingGarbage(bytes);
  if (garbage > 0) return {FrameOutcome::kSkip, garbage};
  if (bytes.size() < 3) return {FrameOutcome::kNeedMore, 0};
  if (bytes[2] == 0xFF) return {FrameOutcome::kSkip, 1};  // FF FF FF: the header starts later
  if (bytes[2] == 0xFD && filter != ProtocolFilter::kV1) {
    if (bytes.size() < 4) return {FrameOutcome::kNeedMore, 0};
    if (bytes[3] == 0x00) return ParseV2(bytes, kind, out);
  }
  if (filter == ProtocolFilter::kV2) return {FrameOutcome::kSkip, 1};
  return ParseV1(bytes, kind, out);
}

}  // namespace handpick::hardware::dynamixel
