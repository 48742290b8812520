#include "robot_server/hardware/dynamixel/protocol.h"

namespace handpick::hardware::dynamixel {

bool Packet::AppendLe(std::uint32_t value, std::size_t size) {
  if (param_count + size > params.size()) return false;
  WriteLe(value, size, params.data() + param_count);
  param_count = static_cast<std::uint16_t>(param_count + size);
  return true;
}

bool Packet::Append(std::span<const std::uint8_t> bytes) {
  if (param_count + bytes.size() > params.size()) return false;
  for (std::uint8_t byte : bytes) params[param_count++] = byte;
  return true;
}

std::uint32_t ReadLe(std::span<const std::uint8_t> bytes, std::size_t size) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < size && i < bytes.size(); ++i) {
    value |= static_cast<std::uint32_t>(bytes[i]) << (8 * i);
  }
  return value;
}

void WriteLe(std::uint32_t value, std::size_t size, std::uint8_t* out) {
  for (std::size_t i = 0; i < size; ++i) out[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

}  // namespace handpick::hardware::dynamixel
