// MCAP writer -> reader round trips, compression kinds, CRC checks and files cut short.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shared/mcap/mcap_reader.h"
#include "shared/mcap/mcap_writer.h"

namespace handpick::mcap {
namespace {

struct Written {
  std::string bytes;
  std::vector<std::string> payloads;
  McapWriterStats stats;
};

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / (name + ".mcap");
}

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

// Two channels, `count` messages alternating between them, chunks of `chunk_size` bytes.
Written WriteSample(Compression compression, int count, std::size_t chunk_size,
                    const std::string& name) {
  const auto path = TempPath(name);
  Written out;
  {
    McapWriter writer(path, {.compression = compression, .chunk_size_bytes = chunk_size});
    const std::uint16_t schema = writer.AddSchema("test.Thing", "protobuf", "descriptor-bytes");
    const std::uint16_t a = writer.AddChannel(schema, "/arm1/a", "protobuf", {{"k", "v"}});
    const std::uint16_t b = writer.AddChannel(schema, "/arm1/b", "protobuf");
    for (int i = 0; i < count; ++i) {
      out.payloads.push_back("payload-" + std::to_string(i) + std::string(i % 7, 'x'));
      const auto time = static_cast<std::uint64_t>(1'000'000'000 + i * 1000);
      EXPECT_EQ(writer.WriteMessage(i % 2 == 0 ? a : b, static_cast<std::uint32_t>(i), time,
                                    time - 5, out.payloads.back()),
                WriteStatus::kOk);
    }
    EXPECT_EQ(writer.Close(), WriteStatus::kOk);
    out.stats = writer.stats();
  }
  out.bytes = ReadBytes(path);
  return out;
}

std::vector<std::string> ReadAllPayloads(McapReader& reader) {
  std::vector<std::string> payloads;
  while (auto message = reader.Next()) payloads.emplace_back(message->data);
  return payloads;
}

class CompressionRoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(CompressionRoundTrip, ReaderReturnsEveryMessageWithItsChannelAndTimes) {
  const Written file = WriteSample(GetParam(), 200, 512, "round_trip");
  McapReader reader(file.bytes);
  std::vector<std::string> payloads;
  int index = 0;
  while (auto message = reader.Next()) {
    ASSERT_NE(message->channel, nullptr);
    EXPECT_EQ(message->channel->topic, index % 2 == 0 ? "/arm1/a" : "/arm1/b");
    EXPECT_EQ(message->sequence, static_cast<std::uint32_t>(index));
    EXPECT_EQ(message->log_time_ns, 1'000'000'000u + static_cast<std::uint64_t>(index) * 1000);
    EXPECT_EQ(message->publish_time_ns, message->log_time_ns - 5);
    payloads.emplace_back(message->data);
    ++index;
  }
  EXPECT_EQ(reader.end(), ReadEnd::kComplete) << reader.detail();
  EXPECT_EQ(payloads, file.payloads);
  EXPECT_EQ(reader.data_crc_ok(), std::optional<bool>(true));
  EXPECT_GT(reader.chunks_read(), 1u);
  EXPECT_EQ(reader.chunks_read(), file.stats.chunks);
  ASSERT_EQ(reader.schemas().size(), 1u);
  EXPECT_EQ(reader.schemas().at(1).data, "descriptor-bytes");
  EXPECT_EQ(reader.channels().at(0).metadata.at("k"), "v");
}

TEST_P(CompressionRoundTrip, StatisticsCountMessagesPerChannel) {
  const Written file = WriteSample(GetParam(), 51, 300, "statistics");
  McapReader reader(file.bytes);
  ReadAllPayloads(reader);
  ASSERT_TRUE(reader.statistics().has_value());
  const McapStatistics& stats = *reader.statistics();
  EXPECT_EQ(stats.message_count, 51u);
  EXPECT_EQ(stats.channel_message_counts.at(0), 26u);
  EXPECT_EQ(stats.channel_message_counts.at(1), 25u);
  EXPECT_EQ(stats.channel_count, 2u);
  EXPECT_EQ(stats.schema_count, 1u);
  EXPECT_EQ(stats.chunk_count, file.stats.chunks);
  EXPECT_EQ(stats.message_start_time, 1'000'000'000u);
  EXPECT_EQ(stats.message_end_time, 1'000'000'000u + 50'000u);
}

INSTANTIATE_TEST_SUITE_P(Kinds, CompressionRoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd,
                                           Compression::kLz4));

TEST(McapCompression, ZstdAndLz4ShrinkRepetitivePayloads) {
  const Written none = WriteSample(Compression::kNone, 400, 4096, "size_none");
  const Written zstd = WriteSample(Compression::kZstd, 400, 4096, "size_zstd");
  const Written lz4 = WriteSample(Compression::kLz4, 400, 4096, "size_lz4");
  EXPECT_LT(zstd.bytes.size(), none.bytes.size());
  EXPECT_LT(lz4.bytes.size(), none.bytes.size());
  EXPECT_EQ(none.stats.compressed_chunk_bytes, none.stats.uncompressed_chunk_bytes);
}

// Cutting the file at every byte: the reader never fails hard, returns exactly the messages
// of the chunks that are complete before the cut, in order, and reports truncation.
TEST(McapTruncation, EveryCutYieldsTheMessagesOfTheCompleteChunks) {
  const Written file = WriteSample(Compression::kZstd, 40, 200, "truncation");
  McapReader whole(file.bytes);
  ReadAllPayloads(whole);
  ASSERT_EQ(whole.end(), ReadEnd::kComplete);
  std::size_t previous = 0;
  for (std::size_t cut = 0; cut < file.bytes.size(); ++cut) {
    McapReader reader(file.bytes.substr(0, cut));
    const std::vector<std::string> payloads = ReadAllPayloads(reader);
    ASSERT_EQ(reader.end(), ReadEnd::kTruncated) << "cut at " << cut << ": " << reader.detail();
    ASSERT_LE(reader.stop_offset(), cut);
    ASSERT_GE(payloads.size(), previous) << "cut at " << cut;
    ASSERT_TRUE(std::equal(payloads.begin(), payloads.end(), file.payloads.begin()))
        << "cut at " << cut;
    previous = payloads.size();
  }
  EXPECT_EQ(previous, file.payloads.size());
}

TEST(McapTruncation, AChunkIsReadableOnceItsRecordIsComplete) {
  // A large chunk size: the first message's chunk is only written by the explicit flush.
  const auto path = TempPath("flushed");
  McapWriter writer(path, {.compression = Compression::kLz4, .chunk_size_bytes = 1u << 20});
  const std::uint16_t channel =
      writer.AddChannel(writer.AddSchema("s", "protobuf", ""), "/c", "protobuf");
  ASSERT_EQ(writer.WriteMessage(channel, 0, 10, 10, "first"), WriteStatus::kOk);
  ASSERT_EQ(writer.FlushChunk(), WriteStatus::kOk);
  ASSERT_EQ(writer.WriteMessage(channel, 1, 20, 20, "buffered"), WriteStatus::kOk);
  // Read while the writer is still open, as after a SIGKILL.
  McapReader reader(ReadBytes(path));
  EXPECT_EQ(ReadAllPayloads(reader), std::vector<std::string>{"first"});
  EXPECT_EQ(reader.end(), ReadEnd::kTruncated);
}

TEST(McapCorruption, AFlippedChunkByteFailsTheChunkCrcOrDecompression) {
  Written file = WriteSample(Compression::kNone, 10, 1u << 16, "corrupt");
  const std::size_t at = file.bytes.find("payload-3");
  ASSERT_NE(at, std::string::npos);
  file.bytes[at] = 'P';
  McapReader reader(file.bytes);
  EXPECT_TRUE(ReadAllPayloads(reader).empty());
  EXPECT_EQ(reader.end(), ReadEnd::kCorrupt);
  EXPECT_NE(reader.detail().find("CRC"), std::string::npos) << reader.detail();
}

TEST(McapCorruption, NotAnMcapFileIsReportedAtOffsetZero) {
  McapReader reader(std::string("{\"json\": true}\n"));
  EXPECT_FALSE(reader.Next().has_value());
  EXPECT_EQ(reader.end(), ReadEnd::kCorrupt);
  EXPECT_EQ(reader.stop_offset(), 0u);
}

TEST(McapWriterErrors, UnknownChannelAndWritesAfterCloseAreRefused) {
  McapWriter writer(TempPath("errors"), {});
  EXPECT_EQ(writer.WriteMessage(3, 0, 0, 0, "x"), WriteStatus::kUnknownChannel);
  EXPECT_EQ(writer.Close(), WriteStatus::kOk);
  EXPECT_EQ(writer.WriteMessage(0, 0, 0, 0, "x"), WriteStatus::kClosed);
}

TEST(McapWriterErrors, AnUnwritableDirectoryThrowsWithThePath) {
  try {
    McapWriter writer("/nonexistent-dir/x.mcap", {});
    FAIL() << "expected McapError";
  } catch (const McapError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-dir/x.mcap"), std::string::npos);
  }
}

}  // namespace
}  // namespace handpick::mcap
