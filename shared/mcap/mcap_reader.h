// Sequential MCAP reader: walks the records from the start, decompressing chunks (checking
// their CRC) and returning messages in file order. It never needs the summary, so a file cut
// short (recorder killed) still yields every message of every complete chunk; end() and
// stop_offset() say whether the file was complete and where reading stopped.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "shared/mcap/chunk_codec.h"

namespace handpick::mcap {

struct McapSchema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct McapChannel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

struct McapStatistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

// A message; `data` is valid until the next call of Next().
struct McapMessageView {
  const McapChannel* channel = nullptr;  // nullptr when the file never defined the channel
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::string_view data;
};

enum class ReadEnd {
  kReading,    // Next() has not reached the end yet
  kComplete,   // footer and closing magic read
  kTruncated,  // the file ends inside a record (or before the footer)
  kCorrupt,    // bad magic, a malformed record or a chunk failing its CRC / decompression
};

std::string_view ReadEndName(ReadEnd end);

class McapReader {
 public:
  explicit McapReader(std::string bytes);
  // Reads the whole file into memory; throws McapError (mcap_writer.h) when it cannot.
  static McapReader FromFile(const std::filesystem::path& path);

  // The next message in file order, or std::nullopt once reading ended (see end()).
  std::optional<McapMessageView> Next();

  ReadEnd end() const { return end_; }
  // Offset of the first byte not understood (the file size when complete).
  std::uint64_t stop_offset() const { return stop_offset_; }
  // Why reading stopped, for messages: "chunk at 1234: CRC mismatch".
  const std::string& detail() const { return detail_; }

  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  const std::map<std::uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, McapChannel>& channels() const { return channels_; }
  const std::optional<McapStatistics>& statistics() const { return statistics_; }
  // Set once the DataEnd record was read: its CRC matched the data section (or was 0).
  std::optional<bool> data_crc_ok() const { return data_crc_ok_; }
  std::uint64_t chunks_read() const { return chunks_read_; }

 private:
  std::optional<McapMessageView> NextInChunk();
  bool ReadTopRecord();
  bool ReadChunk(std::string_view content, std::uint64_t offset);
  bool ReadDefinition(std::uint8_t opcode, std::string_view content);
  void Stop(ReadEnd end, std::uint64_t offset, std::string detail);

  std::string bytes_;
  std::size_t position_ = 0;
  std::string chunk_;  // the current chunk's decompressed records
  std::size_t chunk_position_ = 0;
  bool in_chunk_ = false;
  ChunkCodec codec_;
  ReadEnd end_ = ReadEnd::kReading;
  std::uint64_t stop_offset_ = 0;
  std::string detail_;
  std::string profile_;
  std::string library_;
  std::map<std::uint16_t, McapSchema> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::optional<McapStatistics> statistics_;
  std::optional<bool> data_crc_ok_;
  std::uint64_t chunks_read_ = 0;
  std::optional<McapMessageView> pending_;  // a message found outside any chunk
};

}  // namespace handpick::mcap
