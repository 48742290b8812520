// Turns a byte stream in arbitrary chunks into Dynamixel packets, resynchronising after
// garbage, truncation and checksum failures. Fixed buffer, no allocation.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "robot_server/hardware/dynamixel/packet_codec.h"
#include "robot_server/hardware/dynamixel/protocol.h"

namespace handpick::hardware::dynamixel {

enum class DecodeEvent : std::uint8_t {
  kPacket,    // *out holds the next valid packet
  kNeedMore,  // every buffered byte is used or waits for more input
  kCorrupt,   // a frame failed its checksum/CRC or had an impossible length
};

class StreamDecoder {
 public:
  StreamDecoder(PacketKind kind, ProtocolFilter filter) : kind_(kind), filter_(filter) {}

  // Appends received bytes. When the buffer is full the oldest bytes are dropped (they can
  // never complete a frame this decoder accepts).
  void Feed(std::span<const std::uint8_t> bytes);
  // Decodes the next event from the buffered bytes.
  DecodeEvent Next(Packet* out);
  // Forgets every buffered byte, e.g. before a new request.
  void Reset();
  // Chooses the protocols accepted from now on.
  void set_filter(ProtocolFilter filter) { filter_ = filter; }

  std::size_t buffered() const { return end_ - begin_; }
  std::uint64_t skipped_bytes() const { return skipped_bytes_; }

 private:
  void Compact();

  PacketKind kind_;
  ProtocolFilter filter_;
  std::array<std::uint8_t, 2 * kMaxFrameBytes> buffer_{};
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  std::uint64_t skipped_bytes_ = 0;
};

// What ParseStatus found in a byte string.
struct ParseSummary {
  std::size_t packets = 0;
  std::size_t corrupt_frames = 0;
};

// Decodes every status packet in `bytes` (any protocol), calling `on_packet(const Packet&)`
// for each; the entry point for fuzzing and for tests of whole captures.
template <typename OnPacket>
ParseSummary ParseStatus(std::span<const std::uint8_t> bytes, OnPacket&& on_packet,
                         ProtocolFilter filter = ProtocolFilter::kBoth) {
  StreamDecoder decoder(PacketKind::kStatus, filter);
  ParseSummary summary;
  Packet packet;
  constexpr std::size_t kChunk = 64;
  for (std::size_t offset = 0; offset < bytes.size(); offset += kChunk) {
    decoder.Feed(bytes.subspan(offset, std::min(kChunk, bytes.size() - offset)));
    for (DecodeEvent event; (event = decoder.Next(&packet)) != DecodeEvent::kNeedMore;) {
      if (event == DecodeEvent::kPacket) {
        ++summary.packets;
        on_packet(packet);
      } else {
        ++summary.corrupt_frames;
      }
    }
  }
  return summary;
}

}  // namespace handpick::hardware::dynamixel
