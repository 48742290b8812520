// Builders of the instruction packets the controller sends and of the status packets a
// servo sends back (the virtual bus uses the latter). All return fixed-size Packets.
#pragma once

#include <cstdint>
#include <span>

#include "robot_server/hardware/dynamixel/protocol.h"

namespace handpick::hardware::dynamixel {

Packet MakePing(Protocol protocol, std::uint8_t id);
// READ `length` bytes from `address` (1.0: 1-byte address and length, 2.0: 2-byte each).
Packet MakeRead(Protocol protocol, std::uint8_t id, std::uint16_t address, std::uint16_t length);
Packet MakeWrite(Protocol protocol, std::uint8_t id, std::uint16_t address,
                 std::span<const std::uint8_t> data);
Packet MakeReboot(Protocol protocol, std::uint8_t id);

// SYNC WRITE of `length` bytes at `address`; add one entry per servo.
Packet MakeSyncWrite(Protocol protocol, std::uint16_t address, std::uint16_t length);
// Appends one servo's data (exactly the header's length); false when it does not fit.
bool AddSyncWriteEntry(Packet* sync_write, std::uint8_t id, std::span<const std::uint8_t> data);

// Protocol 1.0 BULK READ (MX series); add one (id, address, length) per servo.
Packet MakeBulkRead1();
bool AddBulkReadEntry(Packet* bulk_read, std::uint8_t id, std::uint8_t address,
                      std::uint8_t length);

// Protocol 2.0 SYNC READ of `length` bytes at `address`; add one id per servo.
Packet MakeSyncRead2(std::uint16_t address, std::uint16_t length);
bool AddSyncReadId(Packet* sync_read, std::uint8_t id);

// A servo's status reply.
Packet MakeStatus(Protocol protocol, std::uint8_t id, std::uint8_t error,
                  std::span<const std::uint8_t> data);

// Address and length fields of READ / SYNC WRITE / SYNC READ are 1 byte in 1.0, 2 in 2.0.
inline std::size_t AddressBytes(Protocol protocol) { return protocol == Protocol::kV1 ? 1 : 2; }

}  // namespace handpick::hardware::dynamixel
