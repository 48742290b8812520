#include "shared/mcap/mcap_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "shared/mcap/mcap_records.h"

namespace handpick::mcap {

struct McapWriter::ChannelInfo {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> index;  // (log time, offset in chunk)
  std::uint64_t message_count = 0;
};

struct McapWriter::ChunkIndexEntry {
  std::uint64_t start_time = 0;
  std::uint64_t end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::vector<std::pair<std::uint16_t, std::uint64_t>> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

std::string_view WriteStatusName(WriteStatus status) {
  switch (status) {
    case WriteStatus::kOk:
      return "ok";
    case WriteStatus::kIoError:
      return "write error";
    case WriteStatus::kCompressionError:
      return "compression error";
    case WriteStatus::kUnknownChannel:
      return "unknown channel";
    case WriteStatus::kClosed:
      return "writer closed";
  }
  return "unknown";
}

McapWriter::McapWriter(const std::filesystem::path& path, McapWriterOptions options)
    : options_(std::move(options)) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw McapError("cannot create MCAP file " + path.string() + ": " + std::strerror(errno) +
                    "; check the directory exists and is writable");
  }
  chunk_records_.reserve(options_.chunk_size_bytes + options_.chunk_size_bytes / 4);
  scratch_.assign(kMagicView);
  RecordBuilder builder(&scratch_);
  const std::size_t header = builder.BeginRecord(Opcode::kHeader);
  builder.String(options_.profile);
  builder.String(options_.library);
  builder.EndRecord(header);
  if (WriteToFile(scratch_) != WriteStatus::kOk) {
    throw McapError("cannot write MCAP header to " + path.string() + ": " +
                    std::strerror(errno_value_));
  }
}

McapWriter::~McapWriter() {
  if (!closed_) (void)Close();
}

std::uint16_t McapWriter::AddSchema(std::string_view name, std::string_view encoding,
                                    std::string_view data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  std::string& record = schema_records_.emplace_back();
  RecordBuilder builder(&record);
  const std::size_t start = builder.BeginRecord(Opcode::kSchema);
  builder.U16(id);
  builder.String(name);
  builder.String(encoding);
  builder.String(data);
  builder.EndRecord(start);
  (void)WriteToFile(record);  // an I/O error shows again on the next message or Close()
  return id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, std::string_view topic,
                                     std::string_view message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  std::string& record = channel_records_.emplace_back();
  RecordBuilder builder(&record);
  const std::size_t start = builder.BeginRecord(Opcode::kChannel);
  builder.U16(id);
  builder.U16(schema_id);
  builder.String(topic);
  builder.String(message_encoding);
  const std::size_t map = builder.BeginU32Length();
  for (const auto& [key, value] : metadata) {
    builder.String(key);
    builder.String(value);
  }
  builder.EndU32Length(map);
  builder.EndRecord(start);
  channels_.emplace_back();
  (void)WriteToFile(record);
  return id;
}

WriteStatus McapWriter::WriteMessage(std::uint16_t channel_id, std::uint32_t sequence,
                                     std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                                     std::string_view data) {
  if (closed_) return WriteStatus::kClosed;
  if (channel_id >= channels_.size()) return WriteStatus::kUnknownChannel;
  const std::uint64_t offset = chunk_records_.size();
  RecordBuilder builder(&chunk_records_);
  const std::size_t start = builder.BeginRecord(Opcode::kMessage);
  builder.U16(channel_id);
  builder.U32(sequence);
  builder.U64(log_time_ns);
  builder.U64(publish_time_ns);
  builder.Bytes(data);
  builder.EndRecord(start);

  ChannelInfo& channel = channels_[channel_id];
  channel.index.emplace_back(log_time_ns, offset);
  ++channel.message_count;
  const bool first_in_chunk = offset == 0;
  chunk_start_time_ = first_in_chunk ? log_time_ns : std::min(chunk_start_time_, log_time_ns);
  chunk_end_time_ = first_in_chunk ? log_time_ns : std::max(chunk_end_time_, log_time_ns);
  ++stats_.messages;
  stats_.message_bytes += data.size();
  if (chunk_records_.size() >= options_.chunk_size_bytes) return WriteChunkRecord();
  return WriteStatus::kOk;
}

WriteStatus McapWriter::FlushChunk() {
  if (closed_) return WriteStatus::kClosed;
  return WriteChunkRecord();
}

// The open chunk and its message indexes, in one write so a kill leaves both or neither.
WriteStatus McapWriter::WriteChunkRecord() {
  if (chunk_records_.empty()) return WriteStatus::kOk;
  if (!codec_.Compress(options_.compression, chunk_records_, &compressed_)) {
    return WriteStatus::kCompressionError;
  }
  scratch_.clear();
  RecordBuilder builder(&scratch_);
  const std::size_t start = builder.BeginRecord(Opcode::kChunk);
  builder.U64(chunk_start_time_);
  builder.U64(chunk_end_time_);
  builder.U64(chunk_records_.size());
  builder.U32(Crc32(0, chunk_records_));
  builder.String(CompressionName(options_.compression));
  builder.U64(compressed_.size());
  builder.Bytes(compressed_);
  builder.EndRecord(start);

  ChunkIndexEntry& entry = chunk_indexes_.emplace_back();
  entry.start_time = chunk_start_time_;
  entry.end_time = chunk_end_time_;
  entry.chunk_start_offset = stats_.file_bytes;
  entry.chunk_length = scratch_.size();
  entry.compressed_size = compressed_.size();
  entry.uncompressed_size = chunk_records_.size();
  AppendMessageIndexes(&scratch_);
  entry.message_index_length = scratch_.size() - entry.chunk_length;

  message_start_time_ =
      stats_.chunks == 0 ? chunk_start_time_ : std::min(message_start_time_, chunk_start_time_);
  message_end_time_ = std::max(message_end_time_, chunk_end_time_);
  ++stats_.chunks;
  stats_.uncompressed_chunk_bytes += chunk_records_.size();
  stats_.compressed_chunk_bytes += compressed_.size();
  chunk_records_.clear();
  return WriteToFile(scratch_);
}

// One MessageIndex per channel with messages in the chunk, entries sorted by log time.
void McapWriter::AppendMessageIndexes(std::string* out) {
  ChunkIndexEntry& entry = chunk_indexes_.back();
  RecordBuilder builder(out);
  for (std::size_t id = 0; id < channels_.size(); ++id) {
    auto& index = channels_[id].index;
    if (index.empty()) continue;
    std::stable_sort(index.begin(), index.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    entry.message_index_offsets.emplace_back(static_cast<std::uint16_t>(id),
                                             entry.chunk_start_offset + out->size());
    const std::size_t start = builder.BeginRecord(Opcode::kMessageIndex);
    builder.U16(static_cast<std::uint16_t>(id));
    const std::size_t array = builder.BeginU32Length();
    for (const auto& [time, offset] : index) {
      builder.U64(time);
      builder.U64(offset);
    }
    builder.EndU32Length(array);
    builder.EndRecord(start);
    index.clear();
  }
}

WriteStatus McapWriter::Close() {
  if (closed_) return WriteStatus::kClosed;
  WriteStatus status = WriteChunkRecord();
  scratch_.clear();
  RecordBuilder builder(&scratch_);
  const std::size_t data_end = builder.BeginRecord(Opcode::kDataEnd);
  builder.U32(data_crc_);
  builder.EndRecord(data_end);
  const std::uint64_t summary_start = stats_.file_bytes + scratch_.size();
  std::string summary;
  AppendSummary(&summary, summary_start);
  scratch_.append(summary);
  if (status == WriteStatus::kOk) status = WriteToFile(scratch_);
  scratch_.assign(kMagicView);
  if (status == WriteStatus::kOk) status = WriteToFile(scratch_);
  closed_ = true;
  if (::close(fd_) != 0 && status == WriteStatus::kOk) {
    errno_value_ = errno;
    status = WriteStatus::kIoError;
  }
  return status;
}

// Summary groups (schemas, channels, statistics, chunk indexes), their SummaryOffsets and the
// Footer whose CRC covers the summary up to its own summary_offset_start field.
void McapWriter::AppendSummary(std::string* out, std::uint64_t summary_start) {
  struct Group {
    Opcode opcode;
    std::size_t begin;
    std::size_t end;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode opcode, auto&& append) {
    const std::size_t begin = out->size();
    append();
    if (out->size() > begin) groups.push_back({opcode, begin, out->size()});
  };
  group(Opcode::kSchema, [&] {
    for (const std::string& record : schema_records_) out->append(record);
  });
  group(Opcode::kChannel, [&] {
    for (const std::string& record : channel_records_) out->append(record);
  });
  group(Opcode::kStatistics, [&] { AppendStatistics(out); });
  group(Opcode::kChunkIndex, [&] {
    for (const ChunkIndexEntry& entry : chunk_indexes_) AppendChunkIndex(out, entry);
  });
  const std::uint64_t summary_offset_start = summary_start + out->size();
  RecordBuilder builder(out);
  for (const Group& each : groups) {
    const std::size_t start = builder.BeginRecord(Opcode::kSummaryOffset);
    builder.U8(static_cast<std::uint8_t>(each.opcode));
    builder.U64(summary_start + each.begin);
    builder.U64(each.end - each.begin);
    builder.EndRecord(start);
  }
  // The footer's length is written up front because the CRC covers it.
  constexpr std::uint64_t kFooterContentBytes = 8 + 8 + 4;
  builder.U8(static_cast<std::uint8_t>(Opcode::kFooter));
  builder.U64(kFooterContentBytes);
  builder.U64(summary_start);
  builder.U64(summary_offset_start);
  builder.U32(Crc32(0, *out));
}

void McapWriter::AppendStatistics(std::string* out) {
  RecordBuilder builder(out);
  const std::size_t start = builder.BeginRecord(Opcode::kStatistics);
  builder.U64(stats_.messages);
  builder.U16(static_cast<std::uint16_t>(schema_records_.size()));
  builder.U32(static_cast<std::uint32_t>(channel_records_.size()));
  builder.U32(0);  // attachments
  builder.U32(0);  // metadata
  builder.U32(static_cast<std::uint32_t>(stats_.chunks));
  builder.U64(stats_.messages > 0 ? message_start_time_ : 0);
  builder.U64(stats_.messages > 0 ? message_end_time_ : 0);
  const std::size_t map = builder.BeginU32Length();
  for (std::size_t id = 0; id < channels_.size(); ++id) {
    builder.U16(static_cast<std::uint16_t>(id));
    builder.U64(channels_[id].message_count);
  }
  builder.EndU32Length(map);
  builder.EndRecord(start);
}

void McapWriter::AppendChunkIndex(std::string* out, const ChunkIndexEntry& entry) {
  RecordBuilder builder(out);
  const std::size_t start = builder.BeginRecord(Opcode::kChunkIndex);
  builder.U64(entry.start_time);
  builder.U64(entry.end_time);
  builder.U64(entry.chunk_start_offset);
  builder.U64(entry.chunk_length);
  const std::size_t map = builder.BeginU32Length();
  for (const auto& [channel, offset] : entry.message_index_offsets) {
    builder.U16(channel);
    builder.U64(offset);
  }
  builder.EndU32Length(map);
  builder.U64(entry.message_index_length);
  builder.String(CompressionName(options_.compression));
  builder.U64(entry.compressed_size);
  builder.U64(entry.uncompressed_size);
  builder.EndRecord(start);
}

WriteStatus McapWriter::WriteToFile(std::string_view bytes) {
  data_crc_ = Crc32(data_crc_, bytes);
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      errno_value_ = errno;
      return WriteStatus::kIoError;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
    stats_.file_bytes += static_cast<std::uint64_t>(n);
  }
  return WriteStatus::kOk;
}

}  // namespace handpick::mcap
