// A cursor over a fuzzer's input bytes that hands out typed values; when the bytes run out it
// returns zeros, so a fuzz target never has to check sizes before it takes a value.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <type_traits>

namespace handpick::fuzz {

class FuzzInput {
 public:
  explicit FuzzInput(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  // The next sizeof(T) bytes as a T (raw bits: doubles include NaN and infinities).
  template <typename T>
  requires std::is_trivially_copyable_v<T> T Take() {
    T value{};
    const std::size_t n = std::min(sizeof(T), remaining());
    if (n > 0) std::memcpy(&value, bytes_.data() + offset_, n);
    offset_ += n;
    return value;
  }
  // A value in [0, count) from one byte (count ≤ 256); 0 when count is 0.
  std::size_t TakeIndex(std::size_t count) { return count == 0 ? 0 : Take<std::uint8_t>() % count; }
  bool TakeBool() { return (Take<std::uint8_t>() & 1) != 0; }
  // Up to `max_size` bytes, its length chosen by the next byte pair.
  std::span<const std::uint8_t> TakeBytes(std::size_t max_size) {
    const std::size_t wanted = Take<std::uint16_t>() % (max_size + 1);
    return TakeExactly(std::min(wanted, remaining()));
  }
  // Every byte not yet taken.
  std::span<const std::uint8_t> TakeRest() { return TakeExactly(remaining()); }
  std::string_view TakeRestAsText() {
    const auto rest = TakeRest();
    return {reinterpret_cast<const char*>(rest.data()), rest.size()};
  }

  std::size_t remaining() const { return bytes_.size() - offset_; }
  bool empty() const { return remaining() == 0; }

 private:
  std::span<const std::uint8_t> TakeExactly(std::size_t n) {
    const auto part = bytes_.subspan(offset_, n);
    offset_ += n;
    return part;
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
};

}  // namespace handpick::fuzz
