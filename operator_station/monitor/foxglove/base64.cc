#include "operator_station/monitor/foxglove/base64.h"

#include <cstdint>

namespace handpick::foxglove_bridge {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

char Sextet(std::uint32_t group, int shift) { return kAlphabet[(group >> shift) & 0x3F]; }

}  // namespace

std::string Base64Encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t group = static_cast<std::uint8_t>(bytes[i]) << 16 |
                                static_cast<std::uint8_t>(bytes[i + 1]) << 8 |
                                static_cast<std::uint8_t>(bytes[i + 2]);
    out += {Sextet(group, 18), Sextet(group, 12), Sextet(group, 6), Sextet(group, 0)};
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 0) return out;
  std::uint32_t group = static_cast<std::uint8_t>(bytes[i]) << 16;
  if (rest == 2) group |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
  out += {Sextet(group, 18), Sextet(group, 12), rest == 2 ? Sextet(group, 6) : '=', '='};
  return out;
}

}  // namespace handpick::foxglove_bridge
