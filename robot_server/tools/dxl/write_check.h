// What handpick-dxl may write: a value typed on the command line (SI units or raw) turned into
// a raw value the servo's control table accepts, or a message saying why not. Pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "robot_server/hardware/dynamixel/control_table.h"

namespace handpick::dxl_tool {

namespace dxl = hardware::dynamixel;

// A raw value to write, or the reason it is refused (what, the accepted range, what to do).
struct CheckedValue {
  std::optional<std::uint32_t> raw;
  std::string refusal;
};

// `text` for `item` of `model`: a number in the item's unit (`raw` false) or a raw integer
// (`raw` true), inside the item's accepted range (AcceptedRange) and writable; a baud rate
// must be one of the protocol's standard rates.
CheckedValue CheckWriteValue(const dxl::ServoModel& model, const dxl::ControlItem& item,
                             const std::string& text, bool raw);

// "0 … 4095 (0 … 6.28 rad)": the accepted range of `item` in raw and in its unit.
std::string DescribeRange(const dxl::ServoModel& model, const dxl::ControlItem& item);

// The standard rates of `protocol` as "9600, 57600, …" for messages.
std::string DescribeRates(dxl::Protocol protocol);

}  // namespace handpick::dxl_tool
