// Dynamixel wire vocabulary shared by Protocol 1.0 and 2.0: instruction codes, ids, and the
// fixed-size packet that every encoder and decoder of this folder works on (no allocation).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace handpick::hardware::dynamixel {

enum class Protocol : std::uint8_t { kV1 = 1, kV2 = 2 };

// Instruction codes (the same numbers in both protocols where both have the instruction).
enum Instruction : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kReboot = 0x08,
  kStatus = 0x55,    // 2.0 status packets carry it on the wire; 1.0 status packets use it here too
  kSyncRead = 0x82,  // 2.0 only
  kSyncWrite = 0x83,
  kBulkRead = 0x92,  // 1.0: MX series only
};

inline constexpr std::uint8_t kBroadcastId = 0xFE;
// Largest parameter block this code builds or accepts; longer frames are refused as corrupt.
inline constexpr std::size_t kMaxParams = 320;
// Worst case on the wire: header + length + instruction + error + stuffed params + CRC.
inline constexpr std::size_t kMaxFrameBytes = 12 + kMaxParams + kMaxParams / 3 + 1;

// Whether a frame is a controller's instruction or a servo's status reply.
enum class PacketKind : std::uint8_t { kInstruction, kStatus };

// One decoded or to-be-encoded packet, independent of the protocol's wire layout.
struct Packet {
  Protocol protocol = Protocol::kV1;
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;  // Instruction code; kStatus for status packets
  std::uint8_t error = 0;        // status packets only: the servo's error byte
  std::uint16_t param_count = 0;
  std::array<std::uint8_t, kMaxParams> params{};

  std::span<const std::uint8_t> parameters() const { return {params.data(), param_count}; }
  // Appends `size` bytes of `value`, little-endian; false when the packet is full.
  bool AppendLe(std::uint32_t value, std::size_t size);
  // Appends raw bytes; false when the packet is full.
  bool Append(std::span<const std::uint8_t> bytes);
};

// Little-endian unsigned value of `size` (1, 2 or 4) bytes at `bytes`.
std::uint32_t ReadLe(std::span<const std::uint8_t> bytes, std::size_t size);
// Writes `size` bytes of `value` little-endian into `out`.
void WriteLe(std::uint32_t value, std::size_t size, std::uint8_t* out);

}  // namespace handpick::hardware::dynamixel
