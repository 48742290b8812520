#include "robot_server/hardware/dynamixel/servo_access.h"

#include "robot_server/hardware/dynamixel/instructions.h"

namespace handpick::hardware::dynamixel {

BusStatus PingServo(Transceiver& link, Protocol protocol, std::uint8_t id, PingInfo* info) {
  ReplySlot slot;
  slot.id = id;
  slot.expected_bytes = protocol == Protocol::kV2 ? 3 : 0;
  BusStatus status = link.Transact(MakePing(protocol, id), &slot);
  info->error = slot.error;
  if (status != BusStatus::kOk && status != BusStatus::kServoError) return status;
  if (protocol == Protocol::kV2) {
    info->model_number = static_cast<std::uint16_t>(ReadLe(slot.data, 2));
    info->firmware = slot.data[2];
    return status;
  }
  // 1.0 models share addresses 0 (model number, 2 bytes) and 2 (firmware, 1 byte).
  ReplySlot read;
  read.id = id;
  read.expected_bytes = 3;
  status = link.Transact(MakeRead(protocol, id, 0, 3), &read);
  info->model_number = static_cast<std::uint16_t>(ReadLe(read.data, 2));
  info->firmware = read.data[2];
  info->error = read.error;
  return status;
}

BusStatus ReadItem(Transceiver& link, Protocol protocol, std::uint8_t id, const ControlItem& item,
                   std::uint32_t* value, std::uint8_t* error) {
  ReplySlot slot;
  slot.id = id;
  slot.expected_bytes = item.size;
  const BusStatus status = link.Transact(MakeRead(protocol, id, item.address, item.size), &slot);
  *value = ReadLe(slot.data, item.size);
  if (error != nullptr) *error = slot.error;
  return status;
}

BusStatus WriteItem(Transceiver& link, Protocol protocol, std::uint8_t id, const ControlItem& item,
                    std::uint32_t value, std::uint8_t* error) {
  std::uint8_t bytes[4] = {};
  WriteLe(value, item.size, bytes);
  ReplySlot slot;
  slot.id = id;
  slot.expected_bytes = 0;
  const BusStatus status =
      link.Transact(MakeWrite(protocol, id, item.address, {bytes, item.size}), &slot);
  if (error != nullptr) *error = slot.error;
  return status;
}

std::uint8_t ErrorBitsFromStatus(Protocol protocol, std::uint8_t status_error) {
  if (protocol == Protocol::kV1) return status_error & 0x7F;  // the bits are ServoErrorBits
  switch (status_error & 0x7F) {
    case 0:
      return 0;
    case 3:
      return kErrorChecksum;  // CRC error
    case 4:                   // data range
    case 5:                   // data length
    case 6:
      return kErrorRange;  // data limit
    default:
      return kErrorInstruction;  // result fail, instruction error, access error
  }
}

std::uint8_t ErrorBitsFromHardwareStatus(std::uint8_t hardware_error_status) {
  std::uint8_t bits = 0;
  if (hardware_error_status & 0x01) bits |= kErrorInputVoltage;
  if (hardware_error_status & 0x04) bits |= kErrorOverheating;
  if (hardware_error_status & 0x08) bits |= kErrorRange;         // motor encoder error
  if (hardware_error_status & 0x10) bits |= kErrorInputVoltage;  // electrical shock
  if (hardware_error_status & 0x20) bits |= kErrorOverload;
  return bits;
}

}  // namespace handpick::hardware::dynamixel
