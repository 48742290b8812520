// MCAP record opcodes, the magic and little-endian record encoding helpers (public MCAP spec,
// version 0). Records are opcode (u8), content length (u64), content; strings and byte arrays
// carry a u32 (u64 for chunk records) length prefix.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace handpick::mcap {

// 0x89 "MCAP" "0" "\r\n": at the start and at the end of every file.
inline constexpr std::array<char, 8> kMagic = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::string_view kMagicView(kMagic.data(), kMagic.size());
// Opcode + u64 length in front of every record, bytes.
inline constexpr std::size_t kRecordPrefixBytes = 9;

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Appends little-endian fields to a byte string; the record builder of the writer.
class RecordBuilder {
 public:
  explicit RecordBuilder(std::string* out) : out_(out) {}

  void U8(std::uint8_t value) { out_->push_back(static_cast<char>(value)); }
  void U16(std::uint16_t value) { Little(value, 2); }
  void U32(std::uint32_t value) { Little(value, 4); }
  void U64(std::uint64_t value) { Little(value, 8); }
  // u32 length + bytes.
  void String(std::string_view text);
  // Raw bytes, no prefix.
  void Bytes(std::string_view bytes) { out_->append(bytes); }

  // Starts a record: writes the opcode and a placeholder length; returns the record's offset
  // inside the output, for EndRecord.
  std::size_t BeginRecord(Opcode opcode);
  // Patches the length of the record begun at `record_offset` to what was appended since.
  void EndRecord(std::size_t record_offset);
  // Reserves a u32 length prefix (Map, Array) and returns where it is; EndU32Length patches it.
  std::size_t BeginU32Length();
  void EndU32Length(std::size_t length_offset);

 private:
  void Little(std::uint64_t value, int bytes);
  void PatchLittle(std::size_t offset, std::uint64_t value, int bytes);

  std::string* out_;
};

// The CRC-32 (IEEE, as zlib) MCAP uses, continued from `crc` (0 to start).
std::uint32_t Crc32(std::uint32_t crc, std::string_view bytes);

}  // namespace handpick::mcap
