// Reads little-endian MCAP fields from a byte range; every read is bounds-checked and fails
// (std::nullopt) instead of reading past the end, so a cut or corrupt file never overreads.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace handpick::mcap {

class ByteCursor {
 public:
  explicit ByteCursor(std::string_view bytes) : bytes_(bytes) {}

  std::optional<std::uint8_t> U8() { return Little<std::uint8_t>(1); }
  std::optional<std::uint16_t> U16() { return Little<std::uint16_t>(2); }
  std::optional<std::uint32_t> U32() { return Little<std::uint32_t>(4); }
  std::optional<std::uint64_t> U64() { return Little<std::uint64_t>(8); }
  // u32 length + bytes.
  std::optional<std::string_view> String();
  // u64 length + bytes (chunk records).
  std::optional<std::string_view> LongBytes();
  // The next `count` bytes.
  std::optional<std::string_view> Bytes(std::uint64_t count);
  // Everything not read yet.
  std::string_view Rest() const { return bytes_.substr(position_); }

  std::size_t position() const { return position_; }
  std::size_t remaining() const { return bytes_.size() - position_; }

 private:
  template <class T>
  std::optional<T> Little(int count) {
    if (remaining() < static_cast<std::size_t>(count)) return std::nullopt;
    std::uint64_t value = 0;
    for (int i = 0; i < count; ++i) {
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[position_ + i]))
               << (8 * i);
    }
    position_ += static_cast<std::size_t>(count);
    return static_cast<T>(value);
  }

  std::string_view bytes_;
  std::size_t position_ = 0;
};

}  // namespace handpick::mcap
