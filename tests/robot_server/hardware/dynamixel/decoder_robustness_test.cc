// Randomised robustness of the status decoder: millions of random bytes and mutated frames
// must never crash it, and every packet it accepts must exist verbatim, checksum and all, in
// the input (no false accept). Single-byte corruption of a frame is never accepted.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/hardware/dynamixel/packet_codec.h"
#include "robot_server/hardware/dynamixel/stream_decoder.h"

namespace handpick::hardware::dynamixel {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes Encode(const Packet& packet) {
  std::array<std::uint8_t, kMaxFrameBytes> out{};
  const std::size_t n = EncodeFrame(packet, PacketKind::kStatus, out);
  return Bytes(out.begin(), out.begin() + n);
}

bool Contains(const Bytes& haystack, const Bytes& needle) {
  return std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end()) !=
         haystack.end();
}

Packet RandomStatus(std::mt19937& rng) {
  const Protocol protocol = rng() % 2 ? Protocol::kV1 : Protocol::kV2;
  Bytes data(rng() % 24);
  for (auto& byte : data) byte = rng() % 4 == 0 ? 0xFF : static_cast<std::uint8_t>(rng());
  return MakeStatus(protocol, static_cast<std::uint8_t>(rng() % 253),
                    static_cast<std::uint8_t>(rng()), data);
}

TEST(DecoderRobustness, RandomBytesOnlyYieldPacketsPresentInTheInput) {
  std::mt19937 rng(12345);
  std::size_t accepted = 0;
  for (int round = 0; round < 200; ++round) {
    Bytes input(20000);
    // Bias toward header bytes so that many candidate frames are examined.
    for (auto& byte : input) byte = rng() % 3 == 0 ? 0xFF : (rng() % 5 == 0 ? 0xFD : rng());
    ParseStatus(input, [&](const Packet& packet) {
      ++accepted;
      ASSERT_TRUE(Contains(input, Encode(packet))) << "accepted a packet not in the input";
    });
  }
  SUCCEED() << accepted << " chance-valid frames accepted and verified";
}

TEST(DecoderRobustness, SingleByteMutationsAreNeverAccepted) {
  std::mt19937 rng(777);
  for (int round = 0; round < 100000; ++round) {
    const Packet original = RandomStatus(rng);
    Bytes frame = Encode(original);
    const std::size_t at = rng() % frame.size();
    const auto flip = static_cast<std::uint8_t>(1 + rng() % 255);
    frame[at] ^= flip;
    const Packet sentinel = MakeStatus(original.protocol, 200, 0, {});
    const Bytes tail = Encode(sentinel);
    Bytes stream = frame;
    stream.insert(stream.end(), tail.begin(), tail.end());
    bool saw_sentinel = false;
    std::size_t accepted = 0;
    ParseStatus(
        stream,
        [&](const Packet& packet) {
          ++accepted;
          const Bytes encoded = Encode(packet);
          ASSERT_TRUE(Contains(stream, encoded));
          if (encoded == tail) saw_sentinel = true;
          // The checksum/CRC catches every single-byte change of a frame of unchanged size.
          if (encoded.size() == frame.size() &&
              std::equal(encoded.begin(), encoded.end(), stream.begin())) {
            FAIL() << "mutated frame accepted, byte " << at << " flip " << int(flip);
          }
        },
        FilterFor(original.protocol));
    // The stream recovers: the valid frame after the damaged one is decoded, unless the
    // mutation turned a length field into one that swallows it (then it waits for more).
    if (!saw_sentinel && accepted == 0) {
      StreamDecoder decoder(PacketKind::kStatus, FilterFor(original.protocol));
      decoder.Feed(stream);
      Packet packet;
      while (decoder.Next(&packet) != DecodeEvent::kNeedMore) {
      }
      ASSERT_GT(decoder.buffered(), 0u) << "sentinel lost although nothing is pending";
    }
  }
}

TEST(DecoderRobustness, RandomMutationsOfFrameStreamsNeverFalselyAccept) {
  std::mt19937 rng(4242);
  for (int round = 0; round < 5000; ++round) {
    Bytes stream;
    for (int i = 0; i < 20; ++i) {
      const Bytes frame = Encode(RandomStatus(rng));
      stream.insert(stream.end(), frame.begin(), frame.end());
    }
    for (int m = 0; m < 10; ++m) {
      const std::size_t at = rng() % stream.size();
      switch (rng() % 3) {
        case 0:
          stream[at] = static_cast<std::uint8_t>(rng());
          break;
        case 1:
          stream.erase(stream.begin() + at);
          break;
        default:
          stream.insert(stream.begin() + at, static_cast<std::uint8_t>(rng()));
          break;
      }
    }
    ParseStatus(stream,
                [&](const Packet& packet) { ASSERT_TRUE(Contains(stream, Encode(packet))); });
  }
}

}  // namespace
}  // namespace handpick::hardware::dynamixel
