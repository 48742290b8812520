// Integrity checks of the two protocols: 1.0's inverted byte sum and 2.0's CRC-16.
#pragma once

#include <cstdint>
#include <span>

namespace handpick::hardware::dynamixel {

// Protocol 1.0 checksum: the low byte of the inverted sum of `bytes` (id … last parameter).
std::uint8_t Checksum1(std::span<const std::uint8_t> bytes);

// Protocol 2.0 CRC-16 (polynomial 0x8005, initial value 0, no reflection) over `bytes`,
// continuing from `crc` so a frame can be checked in pieces.
std::uint16_t Crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);

}  // namespace handpick::hardware::dynamixel
