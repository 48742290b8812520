#include "shared/mcap/mcap_reader.h"

#include <fstream>
#include <iterator>
#include <utility>

#include "shared/mcap/byte_cursor.h"
#include "shared/mcap/mcap_records.h"
#include "shared/mcap/mcap_writer.h"

namespace handpick::mcap {
namespace {

std::optional<McapSchema> ParseSchema(std::string_view content) {
  ByteCursor in(content);
  McapSchema schema;
  const auto id = in.U16();
  const auto name = in.String();
  const auto encoding = in.String();
  const auto data = in.String();
  if (!id || !name || !encoding || !data) return std::nullopt;
  return McapSchema{*id, std::string(*name), std::string(*encoding), std::string(*data)};
}

std::optional<McapChannel> ParseChannel(std::string_view content) {
  ByteCursor in(content);
  const auto id = in.U16();
  const auto schema_id = in.U16();
  const auto topic = in.String();
  const auto encoding = in.String();
  const auto metadata_bytes = in.String();  // Map<string, string> with a u32 byte length
  if (!id || !schema_id || !topic || !encoding || !metadata_bytes) return std::nullopt;
  McapChannel channel{*id, *schema_id, std::string(*topic), std::string(*encoding), {}};
  ByteCursor map(*metadata_bytes);
  while (map.remaining() > 0) {
    const auto key = map.String();
    const auto value = map.String();
    if (!key || !value) return std::nullopt;
    channel.metadata.emplace(std::string(*key), std::string(*value));
  }
  return channel;
}

std::optional<McapMessageView> ParseMessage(std::string_view content) {
  ByteCursor in(content);
  const auto channel_id = in.U16();
  const auto sequence = in.U32();
  const auto log_time = in.U64();
  const auto publish_time = in.U64();
  if (!channel_id || !sequence || !log_time || !publish_time) return std::nullopt;
  return McapMessageView{nullptr, *channel_id, *sequence, *log_time, *publish_time, in.Rest()};
}

std::optional<McapStatistics> ParseStatistics(std::string_view content) {
  ByteCursor in(content);
  McapStatistics stats;
  const auto messages = in.U64();
  const auto schemas = in.U16();
  const auto channels = in.U32();
  const auto attachments = in.U32();
  const auto metadata = in.U32();
  const auto chunks = in.U32();
  const auto start = in.U64();
  const auto end = in.U64();
  const auto counts = in.String();
  if (!messages || !schemas || !channels || !attachments || !metadata || !chunks || !start ||
      !end || !counts) {
    return std::nullopt;
  }
  stats = McapStatistics{*messages, *schemas, *channels, *chunks, *start, *end, {}};
  ByteCursor map(*counts);
  while (map.remaining() > 0) {
    const auto channel = map.U16();
    const auto count = map.U64();
    if (!channel || !count) return std::nullopt;
    stats.channel_message_counts[*channel] = *count;
  }
  return stats;
}

}  // namespace

std::string_view ReadEndName(ReadEnd end) {
  switch (end) {
    case ReadEnd::kReading:
      return "reading";
    case ReadEnd::kComplete:
      return "complete";
    case ReadEnd::kTruncated:
      return "truncated";
    case ReadEnd::kCorrupt:
      return "corrupt";
  }
  return "unknown";
}

McapReader::McapReader(std::string bytes) : bytes_(std::move(bytes)) {
  const std::string_view view(bytes_);
  if (view.size() < kMagic.size()) {
    const bool prefix = kMagicView.substr(0, view.size()) == view;
    Stop(prefix ? ReadEnd::kTruncated : ReadEnd::kCorrupt, 0,
         prefix ? "file ends inside the magic" : "not an MCAP file (bad magic)");
  } else if (view.substr(0, kMagic.size()) != kMagicView) {
    Stop(ReadEnd::kCorrupt, 0, "not an MCAP file (bad magic)");
  }
  position_ = kMagic.size();
}

McapReader McapReader::FromFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw McapError("cannot open MCAP file " + path.string() + ": check the path");
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  return McapReader(std::move(bytes));
}

std::optional<McapMessageView> McapReader::Next() {
  while (end_ == ReadEnd::kReading || in_chunk_) {
    if (in_chunk_) {
      if (auto message = NextInChunk()) return message;
      continue;
    }
    if (!ReadTopRecord()) continue;
    if (pending_) return std::exchange(pending_, std::nullopt);
  }
  return std::nullopt;
}

// The next message of the decompressed chunk (definitions inside it are stored on the way).
std::optional<McapMessageView> McapReader::NextInChunk() {
  ByteCursor in(std::string_view(chunk_).substr(chunk_position_));
  const auto opcode = in.U8();
  const auto length = in.U64();
  const auto content = length ? in.Bytes(*length) : std::nullopt;
  if (!opcode || !content) {
    in_chunk_ = false;
    if (chunk_position_ != chunk_.size()) {
      Stop(ReadEnd::kCorrupt, position_, "malformed record inside a chunk");
    }
    return std::nullopt;
  }
  chunk_position_ += in.position();
  if (*opcode != static_cast<std::uint8_t>(Opcode::kMessage)) {
    if (!ReadDefinition(*opcode, *content)) in_chunk_ = false;
    return std::nullopt;
  }
  auto message = ParseMessage(*content);
  if (!message) {
    in_chunk_ = false;
    Stop(ReadEnd::kCorrupt, position_, "malformed message inside a chunk");
    return std::nullopt;
  }
  const auto channel = channels_.find(message->channel_id);
  message->channel = channel == channels_.end() ? nullptr : &channel->second;
  return message;
}

// Reads one record of the file; false when reading stopped (end(), detail()).
bool McapReader::ReadTopRecord() {
  const std::uint64_t offset = position_;
  ByteCursor in(std::string_view(bytes_).substr(position_));
  const auto opcode = in.U8();
  const auto length = in.U64();
  const auto content = length ? in.Bytes(*length) : std::nullopt;
  if (!opcode || !content) {
    Stop(ReadEnd::kTruncated, offset,
         "file ends inside the record at offset " + std::to_string(offset) +
             " (recording cut short)");
    return false;
  }
  position_ += in.position();
  switch (static_cast<Opcode>(*opcode)) {
    case Opcode::kMessage:
      pending_ = ParseMessage(*content);
      if (!pending_) Stop(ReadEnd::kCorrupt, offset, "malformed message record");
      if (pending_) {
        const auto channel = channels_.find(pending_->channel_id);
        pending_->channel = channel == channels_.end() ? nullptr : &channel->second;
      }
      return pending_.has_value();
    case Opcode::kChunk:
      return ReadChunk(*content, offset);
    case Opcode::kDataEnd: {
      ByteCursor crc(*content);
      const auto expected = crc.U32();
      data_crc_ok_ =
          expected &&
          (*expected == 0 || *expected == Crc32(0, std::string_view(bytes_).substr(0, offset)));
      return true;
    }
    case Opcode::kFooter: {
      const bool magic = std::string_view(bytes_).substr(position_) == kMagicView;
      if (magic) Stop(ReadEnd::kComplete, bytes_.size(), "");
      if (!magic) Stop(ReadEnd::kTruncated, position_, "the closing magic is missing or wrong");
      return false;
    }
    default:
      return ReadDefinition(*opcode, *content);
  }
}

bool McapReader::ReadChunk(std::string_view content, std::uint64_t offset) {
  ByteCursor in(content);
  const auto start = in.U64();
  const auto end = in.U64();
  const auto uncompressed_size = in.U64();
  const auto crc = in.U32();
  const auto compression_name = in.String();
  const auto records = in.LongBytes();
  const auto compression = compression_name ? ParseCompression(*compression_name) : std::nullopt;
  const std::string where = "chunk at offset " + std::to_string(offset);
  if (!start || !end || !uncompressed_size || !crc || !records || !compression) {
    Stop(ReadEnd::kCorrupt, offset, where + ": malformed or unknown compression");
    return false;
  }
  if (!codec_.Decompress(*compression, *records, *uncompressed_size, &chunk_)) {
    Stop(ReadEnd::kCorrupt, offset, where + ": does not decompress");
    return false;
  }
  if (*crc != 0 && Crc32(0, chunk_) != *crc) {
    Stop(ReadEnd::kCorrupt, offset, where + ": CRC mismatch");
    return false;
  }
  ++chunks_read_;
  chunk_position_ = 0;
  in_chunk_ = true;
  return true;
}

// Header, Schema, Channel and Statistics are kept; indexes and other records are skipped.
bool McapReader::ReadDefinition(std::uint8_t opcode, std::string_view content) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::kHeader: {
      ByteCursor in(content);
      const auto profile = in.String();
      const auto library = in.String();
      if (profile && library) {
        profile_ = *profile;
        library_ = *library;
        return true;
      }
      break;
    }
    case Opcode::kSchema:
      if (auto schema = ParseSchema(content)) {
        schemas_[schema->id] = std::move(*schema);
        return true;
      }
      break;
    case Opcode::kChannel:
      if (auto channel = ParseChannel(content)) {
        channels_[channel->id] = std::move(*channel);
        return true;
      }
      break;
    case Opcode::kStatistics:
      statistics_ = ParseStatistics(content);
      if (statistics_) return true;
      break;
    default:
      return true;
  }
  Stop(ReadEnd::kCorrupt, position_, "malformed record with opcode " + std::to_string(opcode));
  return false;
}

void McapReader::Stop(ReadEnd end, std::uint64_t offset, std::string detail) {
  if (end_ != ReadEnd::kReading) return;
  end_ = end;
  stop_offset_ = offset;
  detail_ = std::move(detail);
}

}  // namespace handpick::mcap
