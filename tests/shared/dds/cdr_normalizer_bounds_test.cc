// How far Cyclone's normaliser writes past the bytes it checks: the fuzz targets copy samples
// with kNormalizerSlackBytes behind them, as Cyclone's reader has (tests/fuzz/cdr_sample.h).
// If a Cyclone update writes further, this fails, and the slack (and the reader) must be
// looked at again.
#include <dds/ddsi/ddsi_cdrstream.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "handpick.h"
#include "shared/wire/wire_topics.h"
#include "tests/fuzz/cdr_sample.h"

namespace {

constexpr unsigned char kGuard = 0xEE;
constexpr std::size_t kGuardBytes = 64;

// A zeroed sample serialised in the given representation, little-endian or (`swap`, the other
// order on these little-endian hosts) big-endian, cut short at a random length and with a few bytes
// changed to small values (string lengths, enums, booleans), so the normaliser gets deep into the
// type and stops at every place in it.
std::vector<unsigned char> DamagedSample(std::mt19937& rng, const dds_topic_descriptor_t& type,
                                         std::uint32_t xcdr, bool swap) {
  std::vector<char> sample(type.m_size, 0);
  std::vector<unsigned char> bytes;
  if (swap) {
    dds_ostreamBE_t stream;
    dds_ostreamBE_init(&stream, 0, xcdr);
    dds_stream_writeBE(&stream, sample.data(), type.m_ops);
    bytes.assign(stream.x.m_buffer, stream.x.m_buffer + stream.x.m_index);
    dds_ostreamBE_fini(&stream);
  } else {
    dds_ostream_t stream;
    dds_ostream_init(&stream, 0, xcdr);
    dds_stream_write(&stream, sample.data(), type.m_ops);
    bytes.assign(stream.m_buffer, stream.m_buffer + stream.m_index);
    dds_ostream_fini(&stream);
  }
  bytes.resize(rng() % (bytes.size() + 1));
  for (int changes = static_cast<int>(rng() % 4); changes > 0 && !bytes.empty(); --changes) {
    bytes[rng() % bytes.size()] = static_cast<unsigned char>(rng() % 3 == 0 ? rng() : rng() % 8);
  }
  return bytes;
}

struct Normalized {
  bool accepted = false;
  std::size_t overrun = 0;  // the furthest byte past the data that was changed; 0 when none
};

// Normalises `bytes` in place, with guard bytes behind them.
Normalized Normalize(const std::vector<unsigned char>& bytes, bool swap, std::uint32_t xcdr,
                     const dds_topic_descriptor_t& type) {
  std::vector<unsigned char> buffer(bytes);
  buffer.resize(bytes.size() + kGuardBytes, kGuard);
  std::uint32_t offset = 0;
  Normalized result;
  result.accepted = dds_stream_normalize_data(reinterpret_cast<char*>(buffer.data()), &offset,
                                              static_cast<std::uint32_t>(bytes.size()), swap, xcdr,
                                              type.m_ops) != nullptr;
  for (std::size_t i = bytes.size(); i < buffer.size(); ++i) {
    if (buffer[i] != kGuard) result.overrun = i - bytes.size() + 1;
  }
  return result;
}

struct Topic {
  const char* name;
  const dds_topic_descriptor_t* type;
};

TEST(CdrNormalizerBoundsTest, WritesNoFurtherPastTheDataThanTheReaderSlack) {
  // Every row of the topic table, so a new topic is covered without an edit here.
  const Topic topics[] = {
#define HANDPICK_TOPIC_DESCRIPTOR(id, c_type, dds_name, role, mirror) {#c_type, &c_type##_desc},
      HANDPICK_WIRE_TOPICS(HANDPICK_TOPIC_DESCRIPTOR)
#undef HANDPICK_TOPIC_DESCRIPTOR
  };
  std::mt19937 rng(20261218);
  std::size_t worst = 0;
  for (const auto& topic : topics) {
    for (const std::uint32_t xcdr : {1u, 2u}) {
      for (const bool swap : {false, true}) {
        std::size_t furthest = 0;
        int accepted = 0;
        for (int i = 0; i < 4000; ++i) {
          const auto bytes = DamagedSample(rng, *topic.type, xcdr, swap);
          const auto normalized = Normalize(bytes, swap, xcdr, *topic.type);
          furthest = std::max(furthest, normalized.overrun);
          accepted += normalized.accepted ? 1 : 0;
        }
        const auto where = std::string(topic.name) + ", XCDR" + std::to_string(xcdr) +
                           (swap ? ", swapped" : ", native order");
        EXPECT_LE(furthest, handpick::fuzz::kNormalizerSlackBytes) << where;
        EXPECT_GT(accepted, 0) << where << ": no input got through, so the check saw nothing";
        worst = std::max(worst, furthest);
      }
    }
  }
  RecordProperty("furthest_write_past_data_bytes", std::to_string(worst));
}

}  // namespace
