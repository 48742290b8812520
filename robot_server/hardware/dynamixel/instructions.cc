#include "robot_server/hardware/dynamixel/instructions.h"

namespace handpick::hardware::dynamixel {
namespace {

Packet MakeInstruction(Protocol protocol, std::uint8_t id, std::uint8_t instruction) {
  Packet packet;
  packet.protocol = protocol;
  packet.id = id;
  packet.instruction = instruction;
  return packet;
}

}  // namespace

Packet MakePing(Protocol protocol, std::uint8_t id) { return MakeInstruction(protocol, id, kPing); }

Packet MakeRead(Protocol protocol, std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  Packet packet = MakeInstruction(protocol, id, kRead);
  packet.AppendLe(address, AddressBytes(protocol));
  packet.AppendLe(length, AddressBytes(protocol));
  return packet;
}

Packet MakeWrite(Protocol protocol, std::uint8_t id, std::uint16_t address,
                 std::span<const std::uint8_t> data) {
  Packet packet = MakeInstruction(protocol, id, kWrite);
  packet.AppendLe(address, AddressBytes(protocol));
  packet.Append(data);
  return packet;
}

Packet MakeReboot(Protocol protocol, std::uint8_t id) {
  return MakeInstruction(protocol, id, kReboot);
}

Packet MakeSyncWrite(Protocol protocol, std::uint16_t address, std::uint16_t length) {
  Packet packet = MakeInstruction(protocol, kBroadcastId, kSyncWrite);
  packet.AppendLe(address, AddressBytes(protocol));
  packet.AppendLe(length, AddressBytes(protocol));
  return packet;
}

bool AddSyncWriteEntry(Packet* sync_write, std::uint8_t id, std::span<const std::uint8_t> data) {
  const std::size_t field = AddressBytes(sync_write->protocol);
  const std::uint32_t length = ReadLe(sync_write->parameters().subspan(field), field);
  if (data.size() != length || sync_write->param_count + 1 + data.size() > kMaxParams) {
    return false;
  }
  return sync_write->AppendLe(id, 1) && sync_write->Append(data);
}

Packet MakeBulkRead1() {
  Packet packet = MakeInstruction(Protocol::kV1, kBroadcastId, kBulkRead);
  packet.AppendLe(0, 1);  // the 1.0 bulk read's fixed leading parameter
  return packet;
}

bool AddBulkReadEntry(Packet* bulk_read, std::uint8_t id, std::uint8_t address,
                      std::uint8_t length) {
  const std::uint8_t entry[] = {length, id, address};
  return bulk_read->Append(entry);
}

Packet MakeSyncRead2(std::uint16_t address, std::uint16_t length) {
  Packet packet = MakeInstruction(Protocol::kV2, kBroadcastId, kSyncRead);
  packet.AppendLe(address, 2);
  packet.AppendLe(length, 2);
  return packet;
}

bool AddSyncReadId(Packet* sync_read, std::uint8_t id) { return sync_read->AppendLe(id, 1); }

Packet MakeStatus(Protocol protocol, std::uint8_t id, std::uint8_t error,
                  std::span<const std::uint8_t> data) {
  Packet packet = MakeInstruction(protocol, id, kStatus);
  packet.error = error;
  packet.Append(data);
  return packet;
}

}  // namespace handpick::hardware::dynamixel
