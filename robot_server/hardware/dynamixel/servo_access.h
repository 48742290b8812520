// Single-servo operations by control-table item: ping, read, write. Used at configure time
// by the joint bus and by handpick-dxl; each is one exchange on the bus.
#pragma once

#include <cstdint>

#include "robot_server/hardware/dynamixel/control_table.h"
#include "robot_server/hardware/dynamixel/transceiver.h"

namespace handpick::hardware::dynamixel {

struct PingInfo {
  std::uint16_t model_number = 0;  // 2.0 reports it in the ping reply; 1.0 needs a READ
  std::uint8_t firmware = 0;
  std::uint8_t error = 0;
};

// Pings `id`; on Protocol 1.0 also reads the model number and firmware so both are filled.
BusStatus PingServo(Transceiver& link, Protocol protocol, std::uint8_t id, PingInfo* info);
// Reads `item` of servo `id` as a raw value; *error receives the status error byte.
BusStatus ReadItem(Transceiver& link, Protocol protocol, std::uint8_t id, const ControlItem& item,
                   std::uint32_t* value, std::uint8_t* error = nullptr);
// Writes raw `value` to `item` of servo `id` and waits for the acknowledgement.
BusStatus WriteItem(Transceiver& link, Protocol protocol, std::uint8_t id, const ControlItem& item,
                    std::uint32_t value, std::uint8_t* error = nullptr);

// The ServoErrorBits equivalent of a status error byte (2.0: error number and alert bit)
// and, for 2.0, of the Hardware Error Status item.
std::uint8_t ErrorBitsFromStatus(Protocol protocol, std::uint8_t status_error);
std::uint8_t ErrorBitsFromHardwareStatus(std::uint8_t hardware_error_status);
// 2.0: the status error byte's alert flag says "read Hardware Error Status".
inline bool HasAlert(Protocol protocol, std::uint8_t status_error) {
  return protocol == Protocol::kV2 && (status_error & 0x80) != 0;
}

}  // namespace handpick::hardware::dynamixel
