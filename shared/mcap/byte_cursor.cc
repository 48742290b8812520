#include "shared/mcap/byte_cursor.h"

namespace handpick::mcap {

std::optional<std::string_view> ByteCursor::String() {
  const auto length = U32();
  if (!length) return std::nullopt;
  return Bytes(*length);
}

std::optional<std::string_view> ByteCursor::LongBytes() {
  const auto length = U64();
  if (!length) return std::nullopt;
  return Bytes(*length);
}

std::optional<std::string_view> ByteCursor::Bytes(std::uint64_t count) {
  if (count > remaining()) return std::nullopt;
  const std::string_view out = bytes_.substr(position_, static_cast<std::size_t>(count));
  position_ += static_cast<std::size_t>(count);
  return out;
}

}  // namespace handpick::mcap
