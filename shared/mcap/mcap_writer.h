// Writes MCAP files per the public specification: magic, Header, Schema and Channel records,
// Messages grouped in compressed Chunks (zstd/lz4/none, CRC-32 of the uncompressed records)
// each followed by its MessageIndex records, then DataEnd (data-section CRC), a summary
// (schemas, channels, Statistics, ChunkIndex), SummaryOffsets, Footer (summary CRC), magic.
// Every completed chunk is handed to the kernel at once (write(2)), so a killed recorder leaves
// all messages of its finished chunks readable; Close() makes the file complete and indexed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "shared/mcap/chunk_codec.h"

namespace handpick::mcap {

// Thrown when the file cannot be created (start-up only).
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class WriteStatus {
  kOk,
  kIoError,           // write(2) failed (disk full, closed pipe); see errno_value()
  kCompressionError,  // the codec failed
  kUnknownChannel,    // the channel id was never added
  kClosed,            // Close() was already called
};

std::string_view WriteStatusName(WriteStatus status);

struct McapWriterOptions {
  std::string profile{};  // "" = no well-known profile (the messages are protobuf)
  std::string library = "handpick";
  Compression compression = Compression::kZstd;
  // A chunk is closed when its uncompressed records reach this size, bytes.
  std::size_t chunk_size_bytes = 1u << 20;
};

struct McapWriterStats {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t message_bytes = 0;             // payload bytes of every message
  std::uint64_t file_bytes = 0;                // bytes written to the file so far
  std::uint64_t uncompressed_chunk_bytes = 0;  // chunk records before compression
  std::uint64_t compressed_chunk_bytes = 0;    // the same after compression
};

class McapWriter {
 public:
  // Creates (truncates) `path` and writes the magic and Header. Throws McapError.
  McapWriter(const std::filesystem::path& path, McapWriterOptions options);
  // Closes the file properly if Close() was not called (errors are lost then).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Registers a schema (written at once); returns its id (1, 2, ...). `encoding` "protobuf",
  // `data` the serialized FileDescriptorSet.
  std::uint16_t AddSchema(std::string_view name, std::string_view encoding, std::string_view data);
  // Registers a channel (written at once); returns its id (0, 1, ...).
  std::uint16_t AddChannel(std::uint16_t schema_id, std::string_view topic,
                           std::string_view message_encoding,
                           const std::map<std::string, std::string>& metadata = {});

  // Appends one message to the open chunk; writes the chunk when it is full. Times are
  // nanoseconds since the Unix epoch.
  WriteStatus WriteMessage(std::uint16_t channel_id, std::uint32_t sequence,
                           std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                           std::string_view data);
  // Writes the open chunk now (a recorder calls it periodically to bound what a kill loses).
  WriteStatus FlushChunk();
  // Writes the last chunk, DataEnd, summary and footer, and closes the file.
  WriteStatus Close();

  const McapWriterStats& stats() const { return stats_; }
  int errno_value() const { return errno_value_; }

 private:
  struct ChannelInfo;
  struct ChunkIndexEntry;

  WriteStatus WriteToFile(std::string_view bytes);
  WriteStatus WriteChunkRecord();
  void AppendMessageIndexes(std::string* out);
  void AppendSummary(std::string* out, std::uint64_t summary_start);
  void AppendStatistics(std::string* out);
  void AppendChunkIndex(std::string* out, const ChunkIndexEntry& entry);

  McapWriterOptions options_;
  int fd_ = -1;
  bool closed_ = false;
  int errno_value_ = 0;
  std::uint32_t data_crc_ = 0;
  std::string scratch_;        // records being built for the file
  std::string chunk_records_;  // the open chunk's uncompressed records
  std::string compressed_;
  ChunkCodec codec_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  std::uint64_t message_start_time_ = 0;
  std::uint64_t message_end_time_ = 0;
  std::vector<std::string> schema_records_;   // for the summary, by id - 1
  std::vector<std::string> channel_records_;  // for the summary, by id
  std::vector<ChannelInfo> channels_;
  std::vector<ChunkIndexEntry> chunk_indexes_;
  McapWriterStats stats_;
};

}  // namespace handpick::mcap
