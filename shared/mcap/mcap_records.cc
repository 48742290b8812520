#include "shared/mcap/mcap_records.h"

#include <zlib.h>

namespace handpick::mcap {

void RecordBuilder::String(std::string_view text) {
  U32(static_cast<std::uint32_t>(text.size()));
  out_->append(text);
}

std::size_t RecordBuilder::BeginRecord(Opcode opcode) {
  const std::size_t offset = out_->size();
  U8(static_cast<std::uint8_t>(opcode));
  U64(0);
  return offset;
}

void RecordBuilder::EndRecord(std::size_t record_offset) {
  PatchLittle(record_offset + 1, out_->size() - record_offset - kRecordPrefixBytes, 8);
}

std::size_t RecordBuilder::BeginU32Length() {
  const std::size_t offset = out_->size();
  U32(0);
  return offset;
}

void RecordBuilder::EndU32Length(std::size_t length_offset) {
  PatchLittle(length_offset, out_->size() - length_offset - 4, 4);
}

void RecordBuilder::Little(std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out_->push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

void RecordBuilder::PatchLittle(std::size_t offset, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) {
    (*out_)[offset + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * i)) & 0xFF);
  }
}

std::uint32_t Crc32(std::uint32_t crc, std::string_view bytes) {
  // zlib's crc32 takes uInt lengths; feed large inputs in pieces.
  constexpr std::size_t kPiece = 1u << 30;
  while (!bytes.empty()) {
    const std::size_t n = std::min(bytes.size(), kPiece);
    crc = static_cast<std::uint32_t>(
        crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(n)));
    bytes.remove_prefix(n);
  }
  return crc;
}

}  // namespace handpick::mcap
