// Frame encoding/decoding of both protocols against the byte sequences printed in the public
// protocol documentation, stuffing round trips, and the streaming decoder's resynchronisation.
#include <gtest/gtest.h>

#include <vector>

#include "robot_server/hardware/dynamixel/checksum.h"
#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/hardware/dynamixel/packet_codec.h"
#include "robot_server/hardware/dynamixel/stream_decoder.h"

namespace handpick::hardware::dynamixel {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes Encode(const Packet& packet, PacketKind kind) {
  std::array<std::uint8_t, kMaxFrameBytes> out{};
  const std::size_t n = EncodeFrame(packet, kind, out);
  return Bytes(out.begin(), out.begin() + n);
}

std::vector<Packet> DecodeAll(const Bytes& bytes, PacketKind kind, ProtocolFilter filter,
                              std::size_t chunk, std::size_t* corrupt = nullptr) {
  StreamDecoder decoder(kind, filter);
  std::vector<Packet> packets;
  Packet packet;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    decoder.Feed({bytes.data() + i, std::min(chunk, bytes.size() - i)});
    for (DecodeEvent e; (e = decoder.Next(&packet)) != DecodeEvent::kNeedMore;) {
      if (e == DecodeEvent::kPacket) packets.push_back(packet);
      if (e == DecodeEvent::kCorrupt && corrupt != nullptr) ++*corrupt;
    }
  }
  return packets;
}

TEST(Protocol1Codec, PingMatchesTheDocumentedExample) {
  EXPECT_EQ(Encode(MakePing(Protocol::kV1, 1), PacketKind::kInstruction),
            (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));
  EXPECT_EQ(Encode(MakeStatus(Protocol::kV1, 1, 0, {}), PacketKind::kStatus),
            (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));
}

TEST(Protocol1Codec, ReadTemperatureMatchesTheDocumentedExample) {
  EXPECT_EQ(Encode(MakeRead(Protocol::kV1, 1, 0x2B, 1), PacketKind::kInstruction),
            (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC}));
  const Bytes reply = {0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB};
  const auto packets = DecodeAll(reply, PacketKind::kStatus, ProtocolFilter::kV1, 64);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].id, 1);
  EXPECT_EQ(packets[0].error, 0);
  ASSERT_EQ(packets[0].param_count, 1);
  EXPECT_EQ(packets[0].params[0], 0x20);  // 32 °C
}

TEST(Protocol2Codec, CrcOfTheDocumentedPingIs0x4E19) {
  const Bytes body = {0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01};
  EXPECT_EQ(Crc16(body), 0x4E19);
}

TEST(Protocol2Codec, PingAndItsStatusMatchTheDocumentedExample) {
  EXPECT_EQ(Encode(MakePing(Protocol::kV2, 1), PacketKind::kInstruction),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E}));
  const std::uint8_t data[] = {0x06, 0x04, 0x26};  // model 1030, firmware 38
  EXPECT_EQ(
      Encode(MakeStatus(Protocol::kV2, 1, 0, data), PacketKind::kStatus),
      (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x55, 0x00, 0x06, 0x04, 0x26, 0x65, 0x5D}));
}

TEST(Protocol2Codec, ReadPresentPositionMatchesTheDocumentedExample) {
  EXPECT_EQ(
      Encode(MakeRead(Protocol::kV2, 1, 132, 4), PacketKind::kInstruction),
      (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x02, 0x84, 0x00, 0x04, 0x00, 0x1D, 0x15}));
  const Bytes reply = {0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55,
                       0x00, 0xA6, 0x00, 0x00, 0x00, 0x8C, 0xC0};
  const auto packets = DecodeAll(reply, PacketKind::kStatus, ProtocolFilter::kV2, 64);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(ReadLe(packets[0].parameters(), 4), 166u);
}

TEST(Protocol2Codec, StuffsHeaderPatternInParametersAndRoundTrips) {
  const std::uint8_t data[] = {0xFF, 0xFF, 0xFD, 0x01, 0xFF, 0xFF, 0xFF, 0xFD, 0xFD};
  const Packet write = MakeWrite(Protocol::kV2, 7, 0x10, data);
  const Bytes frame = Encode(write, PacketKind::kInstruction);
  // 2 pattern occurrences → 2 extra bytes: header 7 + inst 1 + addr 2 + data 9 + 2 + crc 2.
  EXPECT_EQ(frame.size(), 7u + 1 + 2 + 9 + 2 + 2);
  EXPECT_EQ(frame[5], 1 + 2 + 9 + 2 + 2);  // length counts the stuffed bytes
  const auto packets = DecodeAll(frame, PacketKind::kInstruction, ProtocolFilter::kV2, 64);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].instruction, kWrite);
  EXPECT_EQ(Bytes(packets[0].parameters().begin(), packets[0].parameters().end()),
            (Bytes{0x10, 0x00, 0xFF, 0xFF, 0xFD, 0x01, 0xFF, 0xFF, 0xFF, 0xFD, 0xFD}));
}

TEST(Protocol2Codec, MissingStuffingByteIsRejected) {
  Bytes frame = {0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x55, 0x00, 0xFF, 0xFF, 0xFD};
  const std::uint16_t crc = Crc16(frame);
  frame.push_back(crc & 0xFF);
  frame.push_back(crc >> 8);
  std::size_t corrupt = 0;
  EXPECT_TRUE(DecodeAll(frame, PacketKind::kStatus, ProtocolFilter::kV2, 64, &corrupt).empty());
  EXPECT_GE(corrupt, 1u);
}

TEST(StreamDecoder, StuffedBytesSplitAcrossEveryChunkSizeDecode) {
  const std::uint8_t data[] = {0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFD};
  const Bytes frame = Encode(MakeStatus(Protocol::kV2, 3, 0, data), PacketKind::kStatus);
  for (std::size_t chunk = 1; chunk <= frame.size(); ++chunk) {
    const auto packets = DecodeAll(frame, PacketKind::kStatus, ProtocolFilter::kV2, chunk);
    ASSERT_EQ(packets.size(), 1u) << "chunk " << chunk;
    EXPECT_EQ(packets[0].param_count, 6);
  }
}

TEST(StreamDecoder, SkipsGarbageBeforeAHeader) {
  Bytes stream = {0x00, 0xFF, 0x12, 0xFF, 0xFF, 0xFF};
  const Bytes frame = Encode(MakeStatus(Protocol::kV1, 5, 0x20, {}), PacketKind::kStatus);
  stream.insert(stream.end(), frame.begin(), frame.end());
  const auto packets = DecodeAll(stream, PacketKind::kStatus, ProtocolFilter::kV1, 3);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].id, 5);
  EXPECT_EQ(packets[0].error, 0x20);
}

TEST(StreamDecoder, TruncatedFrameWaitsThenResynchronisesOnTheNextOne) {
  const Bytes first = Encode(MakeStatus(Protocol::kV2, 1, 0, {}), PacketKind::kStatus);
  const Bytes second = Encode(MakeStatus(Protocol::kV2, 2, 0, {}), PacketKind::kStatus);
  Bytes stream(first.begin(), first.end() - 3);  // lost tail
  stream.insert(stream.end(), second.begin(), second.end());
  std::size_t corrupt = 0;
  const auto packets = DecodeAll(stream, PacketKind::kStatus, ProtocolFilter::kV2, 4, &corrupt);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].id, 2);
  EXPECT_GE(corrupt, 1u);
}

TEST(StreamDecoder, BadChecksumAndBadLengthAreReportedNotAccepted) {
  Bytes bad_sum = Encode(MakeStatus(Protocol::kV1, 1, 0, {}), PacketKind::kStatus);
  bad_sum.back() ^= 0x01;
  const Bytes bad_length = {0xFF, 0xFF, 0x01, 0x01, 0x00, 0xFD};
  for (const Bytes& bytes : {bad_sum, bad_length}) {
    std::size_t corrupt = 0;
    EXPECT_TRUE(DecodeAll(bytes, PacketKind::kStatus, ProtocolFilter::kV1, 64, &corrupt).empty());
    EXPECT_EQ(corrupt, 1u);
  }
}

TEST(StreamDecoder, MixedBusDecodesBothProtocolsInOneStream) {
  Bytes stream = Encode(MakePing(Protocol::kV1, 1), PacketKind::kInstruction);
  const Bytes v2 = Encode(MakePing(Protocol::kV2, 3), PacketKind::kInstruction);
  stream.insert(stream.end(), v2.begin(), v2.end());
  const auto packets = DecodeAll(stream, PacketKind::kInstruction, ProtocolFilter::kBoth, 5);
  ASSERT_EQ(packets.size(), 2u);
  EXPECT_EQ(packets[0].protocol, Protocol::kV1);
  EXPECT_EQ(packets[1].protocol, Protocol::kV2);
  EXPECT_EQ(packets[1].id, 3);
}

TEST(Instructions, SyncWriteAndBulkReadLayouts) {
  Packet sync = MakeSyncWrite(Protocol::kV1, 30, 4);
  const std::uint8_t goal[] = {0x00, 0x02, 0x00, 0x00};
  ASSERT_TRUE(AddSyncWriteEntry(&sync, 1, goal));
  EXPECT_FALSE(AddSyncWriteEntry(&sync, 2, std::span(goal).first(3)));  // wrong data length
  EXPECT_EQ(Encode(sync, PacketKind::kInstruction),
            (Bytes{0xFF, 0xFF, 0xFE, 0x09, 0x83, 0x1E, 0x04, 0x01, 0x00, 0x02, 0x00, 0x00,
                   Checksum1(Bytes{0xFE, 0x09, 0x83, 0x1E, 0x04, 0x01, 0x00, 0x02, 0x00, 0x00})}));
  Packet bulk = MakeBulkRead1();
  AddBulkReadEntry(&bulk, 1, 36, 8);
  AddBulkReadEntry(&bulk, 2, 36, 8);
  EXPECT_EQ(Bytes(bulk.parameters().begin(), bulk.parameters().end()),
            (Bytes{0x00, 8, 1, 36, 8, 2, 36}));
}

}  // namespace
}  // namespace handpick::hardware::dynamixel
