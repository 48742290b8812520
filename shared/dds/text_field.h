// Copying text into and out of the contract's bounded strings (fixed char arrays).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string_view>

namespace handpick::dds {

// Copies `text` into `field`, always NUL-terminated (Cyclone rejects a bounded string without
// its terminator). Returns false when `text` was truncated to fit.
template <std::size_t N>
bool SetText(char (&field)[N], std::string_view text) {
  static_assert(N > 0);
  const std::size_t n = std::min(text.size(), N - 1);
  std::memcpy(field, text.data(), n);
  std::memset(field + n, 0, N - n);
  return n == text.size();
}

// The text in `field` up to its terminator (or the whole array if a peer sent none).
template <std::size_t N>
std::string_view TextOf(const char (&field)[N]) {
  return std::string_view(field, strnlen(field, N));
}

// Longest text a field of type `char[N]` holds.
template <std::size_t N>
constexpr std::size_t TextCapacity(const char (&)[N]) {
  return N - 1;
}

}  // namespace handpick::dds
