// Control-table models of the arm's servos (AX-12A, MX-28 on Protocol 1.0, MX-28 with the
// Protocol 2.0 firmware) as data: every item's name, address, size, access and unit, and the
// conversions between raw values and SI units.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "robot_server/hardware/dynamixel/protocol.h"

namespace handpick::hardware::dynamixel {

// The items this project uses, the same meaning in every model.
enum class Item : std::uint8_t {
  kModelNumber,
  kFirmwareVersion,
  kId,
  kBaudRate,
  kReturnDelayTime,
  kMinPositionLimit,  // 1.0: CW angle limit
  kMaxPositionLimit,  // 1.0: CCW angle limit
  kTemperatureLimit,
  kMinVoltageLimit,
  kMaxVoltageLimit,
  kStatusReturnLevel,
  kTorqueEnable,
  kLed,
  kGoalPosition,
  kMovingSpeed,  // 2.0: profile velocity
  kPresentPosition,
  kPresentSpeed,
  kPresentLoad,
  kPresentVoltage,
  kPresentTemperature,
  kMoving,
  kHardwareErrorStatus,  // 2.0 only
};

enum class Access : std::uint8_t { kRead, kReadWrite };

// How an item's raw value maps to a physical quantity (the unit named in UnitName()).
enum class Unit : std::uint8_t {
  kRaw,          // a plain number or flag
  kPosition,     // rad, servo ticks from tick 0
  kSpeed,        // rad/s
  kLoad,         // fraction of maximum torque, signed, −1 … 1
  kVoltage,      // V, 0.1 V per unit
  kTemperature,  // °C, 1 °C per unit
  kReturnDelay,  // µs, 2 µs per unit
  kBaudRate,     // bit/s, from the model's baud code table
};

struct ControlItem {
  Item item;
  std::string_view name;  // snake_case, as typed on handpick-dxl's command line
  std::uint16_t address;
  std::uint8_t size;  // bytes: 1, 2 or 4
  Access access;
  Unit unit;
  std::int32_t initial;  // factory value, used by the virtual bus
};

struct ServoModel {
  std::string_view name;     // configuration name: "ax12a", "mx28-p1", "mx28-p2"
  std::string_view display;  // "MX-28 (Protocol 1.0)"
  Protocol protocol;
  std::uint16_t model_number;
  std::int32_t position_ticks;  // ticks over the position range
  double position_range_rad;    // 300° (AX) or 360° (MX)
  double speed_rpm_per_unit;    // moving speed / present speed resolution
  double no_load_speed_rad_s;   // at 12 V, what moving speed 0 means
  bool supports_bulk_read;      // 1.0 BULK READ (MX only) or 2.0 SYNC READ
  std::span<const ControlItem> items;

  const ControlItem* Find(Item item) const;
  const ControlItem* FindByName(std::string_view name) const;
  // The item that must exist in this model (programming error otherwise).
  const ControlItem& Get(Item item) const;
  double radians_per_tick() const { return position_range_rad / position_ticks; }
};

// The model of configuration name `name`, or nullptr.
const ServoModel* FindModel(std::string_view name);
// The model answering model number `number` in `protocol`, or nullptr.
const ServoModel* FindModelByNumber(Protocol protocol, std::uint16_t number);
std::span<const ServoModel* const> AllModels();

// The unit's symbol for display, e.g. "rad/s".
std::string_view UnitName(Unit unit);

// Raw (as read from the table, `item.size` bytes) → value in the item's unit.
double RawToUnits(const ServoModel& model, const ControlItem& item, std::uint32_t raw);
// Value in the item's unit → raw; nullopt when the value cannot be represented.
std::optional<std::uint32_t> UnitsToRaw(const ServoModel& model, const ControlItem& item,
                                        double value);

// The raw values a writable item accepts (ROBOTIS e-Manual ranges), inclusive.
struct RawRange {
  std::uint32_t min = 0;
  std::uint32_t max = 0;
};
RawRange AcceptedRange(const ServoModel& model, const ControlItem& item);
// True for items kept in EEPROM (they survive a power cycle: id, baud rate, limits, ...).
bool IsPersistent(const ServoModel& model, const ControlItem& item);

// Baud code ↔ bit/s for the model's protocol (1.0: 2 Mbit/s / (code+1) and 250–252; 2.0 table).
std::optional<std::uint32_t> BaudCodeToBps(Protocol protocol, std::uint32_t code);
std::optional<std::uint32_t> BpsToBaudCode(Protocol protocol, std::uint32_t bps);
// The standard rates a scan tries for `protocol`.
std::span<const std::uint32_t> StandardBaudRates(Protocol protocol);

// Signed present speed (1.0: bit 10 is the direction; 2.0: two's complement) in rad/s.
double SpeedRawToRadPerSecond(const ServoModel& model, std::uint32_t raw);
// Moving speed / profile velocity for `rad_per_s` (≤ 0 means the maximum: raw 0).
std::uint32_t RadPerSecondToSpeedRaw(const ServoModel& model, double rad_per_s);
// Signed load fraction (1.0: 0–1023 CCW, 1024–2047 CW; 2.0: signed, 0.1 % per unit).
double LoadRawToFraction(const ServoModel& model, std::uint32_t raw);
std::uint32_t FractionToLoadRaw(const ServoModel& model, double fraction);
// Speed in the present-speed encoding (used by the virtual bus).
std::uint32_t RadPerSecondToPresentSpeedRaw(const ServoModel& model, double rad_per_s);

}  // namespace handpick::hardware::dynamixel
