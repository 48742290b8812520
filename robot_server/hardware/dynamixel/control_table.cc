#include "robot_server/hardware/dynamixel/control_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace handpick::hardware::dynamixel {
namespace {

constexpr Access R = Access::kRead;
constexpr Access RW = Access::kReadWrite;
constexpr double kRadPerSecondPerRpm = 2.0 * std::numbers::pi / 60.0;

// Protocol 1.0 AX-12A (e-Manual control table; model number 12).
constexpr ControlItem kAx12aItems[] = {
    {Item::kModelNumber, "model_number", 0, 2, R, Unit::kRaw, 12},
    {Item::kFirmwareVersion, "firmware_version", 2, 1, R, Unit::kRaw, 24},
    {Item::kId, "id", 3, 1, RW, Unit::kRaw, 1},
    {Item::kBaudRate, "baud_rate", 4, 1, RW, Unit::kBaudRate, 1},
    {Item::kReturnDelayTime, "return_delay_time", 5, 1, RW, Unit::kReturnDelay, 250},
    {Item::kMinPositionLimit, "cw_angle_limit", 6, 2, RW, Unit::kPosition, 0},
    {Item::kMaxPositionLimit, "ccw_angle_limit", 8, 2, RW, Unit::kPosition, 1023},
    {Item::kTemperatureLimit, "temperature_limit", 11, 1, RW, Unit::kTemperature, 70},
    {Item::kMinVoltageLimit, "min_voltage_limit", 12, 1, RW, Unit::kVoltage, 60},
    {Item::kMaxVoltageLimit, "max_voltage_limit", 13, 1, RW, Unit::kVoltage, 140},
    {Item::kStatusReturnLevel, "status_return_level", 16, 1, RW, Unit::kRaw, 2},
    {Item::kTorqueEnable, "torque_enable", 24, 1, RW, Unit::kRaw, 0},
    {Item::kLed, "led", 25, 1, RW, Unit::kRaw, 0},
    {Item::kGoalPosition, "goal_position", 30, 2, RW, Unit::kPosition, 512},
    {Item::kMovingSpeed, "moving_speed", 32, 2, RW, Unit::kSpeed, 0},
    {Item::kPresentPosition, "present_position", 36, 2, R, Unit::kPosition, 512},
    {Item::kPresentSpeed, "present_speed", 38, 2, R, Unit::kSpeed, 0},
    {Item::kPresentLoad, "present_load", 40, 2, R, Unit::kLoad, 0},
    {Item::kPresentVoltage, "present_voltage", 42, 1, R, Unit::kVoltage, 120},
    {Item::kPresentTemperature, "present_temperature", 43, 1, R, Unit::kTemperature, 30},
    {Item::kMoving, "moving", 46, 1, R, Unit::kRaw, 0},
};

// Protocol 1.0 MX-28 (model number 29): the AX layout with a 12-bit encoder.
constexpr ControlItem kMx28P1Items[] = {
    {Item::kModelNumber, "model_number", 0, 2, R, Unit::kRaw, 29},
    {Item::kFirmwareVersion, "firmware_version", 2, 1, R, Unit::kRaw, 41},
    {Item::kId, "id", 3, 1, RW, Unit::kRaw, 1},
    {Item::kBaudRate, "baud_rate", 4, 1, RW, Unit::kBaudRate, 34},
    {Item::kReturnDelayTime, "return_delay_time", 5, 1, RW, Unit::kReturnDelay, 250},
    {Item::kMinPositionLimit, "cw_angle_limit", 6, 2, RW, Unit::kPosition, 0},
    {Item::kMaxPositionLimit, "ccw_angle_limit", 8, 2, RW, Unit::kPosition, 4095},
    {Item::kTemperatureLimit, "temperature_limit", 11, 1, RW, Unit::kTemperature, 80},
    {Item::kMinVoltageLimit, "min_voltage_limit", 12, 1, RW, Unit::kVoltage, 60},
    {Item::kMaxVoltageLimit, "max_voltage_limit", 13, 1, RW, Unit::kVoltage, 160},
    {Item::kStatusReturnLevel, "status_return_level", 16, 1, RW, Unit::kRaw, 2},
    {Item::kTorqueEnable, "torque_enable", 24, 1, RW, Unit::kRaw, 0},
    {Item::kLed, "led", 25, 1, RW, Unit::kRaw, 0},
    {Item::kGoalPosition, "goal_position", 30, 2, RW, Unit::kPosition, 2048},
    {Item::kMovingSpeed, "moving_speed", 32, 2, RW, Unit::kSpeed, 0},
    {Item::kPresentPosition, "present_position", 36, 2, R, Unit::kPosition, 2048},
    {Item::kPresentSpeed, "present_speed", 38, 2, R, Unit::kSpeed, 0},
    {Item::kPresentLoad, "present_load", 40, 2, R, Unit::kLoad, 0},
    {Item::kPresentVoltage, "present_voltage", 42, 1, R, Unit::kVoltage, 120},
    {Item::kPresentTemperature, "present_temperature", 43, 1, R, Unit::kTemperature, 30},
    {Item::kMoving, "moving", 46, 1, R, Unit::kRaw, 0},
};

// MX-28 with the Protocol 2.0 firmware (model number 30), a different layout.
constexpr ControlItem kMx28P2Items[] = {
    {Item::kModelNumber, "model_number", 0, 2, R, Unit::kRaw, 30},
    {Item::kFirmwareVersion, "firmware_version", 6, 1, R, Unit::kRaw, 41},
    {Item::kId, "id", 7, 1, RW, Unit::kRaw, 1},
    {Item::kBaudRate, "baud_rate", 8, 1, RW, Unit::kBaudRate, 1},
    {Item::kReturnDelayTime, "return_delay_time", 9, 1, RW, Unit::kReturnDelay, 250},
    {Item::kTemperatureLimit, "temperature_limit", 31, 1, RW, Unit::kTemperature, 80},
    {Item::kMaxVoltageLimit, "max_voltage_limit", 32, 2, RW, Unit::kVoltage, 160},
    {Item::kMinVoltageLimit, "min_voltage_limit", 34, 2, RW, Unit::kVoltage, 95},
    {Item::kMaxPositionLimit, "max_position_limit", 48, 4, RW, Unit::kPosition, 4095},
    {Item::kMinPositionLimit, "min_position_limit", 52, 4, RW, Unit::kPosition, 0},
    {Item::kTorqueEnable, "torque_enable", 64, 1, RW, Unit::kRaw, 0},
    {Item::kLed, "led", 65, 1, RW, Unit::kRaw, 0},
    {Item::kStatusReturnLevel, "status_return_level", 68, 1, RW, Unit::kRaw, 2},
    {Item::kHardwareErrorStatus, "hardware_error_status", 70, 1, R, Unit::kRaw, 0},
    {Item::kMovingSpeed, "profile_velocity", 112, 4, RW, Unit::kSpeed, 0},
    {Item::kGoalPosition, "goal_position", 116, 4, RW, Unit::kPosition, 2048},
    {Item::kMoving, "moving", 122, 1, R, Unit::kRaw, 0},
    {Item::kPresentLoad, "present_load", 126, 2, R, Unit::kLoad, 0},
    {Item::kPresentSpeed, "present_velocity", 128, 4, R, Unit::kSpeed, 0},
    {Item::kPresentPosition, "present_position", 132, 4, R, Unit::kPosition, 2048},
    {Item::kPresentVoltage, "present_input_voltage", 144, 2, R, Unit::kVoltage, 120},
    {Item::kPresentTemperature, "present_temperature", 146, 1, R, Unit::kTemperature, 30},
};

constexpr double Deg(double degrees) { return degrees * std::numbers::pi / 180.0; }

// No-load speeds at 12 V: AX-12A 59 rpm, MX-28 55 rpm.
const ServoModel kAx12a{
    "ax12a", "AX-12A (Protocol 1.0)",  Protocol::kV1, 12,         1024, Deg(300),
    0.111,   59 * kRadPerSecondPerRpm, false,         kAx12aItems};
const ServoModel kMx28P1{
    "mx28-p1", "MX-28 (Protocol 1.0)",   Protocol::kV1, 29,          4096, Deg(360),
    0.114,     55 * kRadPerSecondPerRpm, true,          kMx28P1Items};
const ServoModel kMx28P2{
    "mx28-p2", "MX-28 (Protocol 2.0)",   Protocol::kV2, 30,          4096, Deg(360),
    0.229,     55 * kRadPerSecondPerRpm, true,          kMx28P2Items};
constexpr std::array<const ServoModel*, 3> kModels = {&kAx12a, &kMx28P1, &kMx28P2};

constexpr std::uint32_t kV1Bauds[] = {9600,   19200,  57600,   115200,  200000,  250000,
                                      400000, 500000, 1000000, 2250000, 2500000, 3000000};
constexpr std::uint32_t kV2Bauds[] = {9600,    57600,   115200,  1000000,
                                      2000000, 3000000, 4000000, 4500000};

// Sign-extends a `size`-byte two's complement value.
std::int32_t SignExtend(std::uint32_t raw, std::size_t size) {
  if (size >= 4) return static_cast<std::int32_t>(raw);
  const std::uint32_t sign = 1u << (8 * size - 1);
  return static_cast<std::int32_t>((raw ^ sign)) - static_cast<std::int32_t>(sign);
}

// 1.0 present speed and load: bits 0–9 magnitude, bit 10 set = CW (negative).
double SignMagnitude(std::uint32_t raw) {
  const double magnitude = static_cast<double>(raw & 0x3FF);
  return (raw & 0x400) ? -magnitude : magnitude;
}

std::uint32_t ToSignMagnitude(double value) {
  const auto magnitude = static_cast<std::uint32_t>(std::min(std::lround(std::abs(value)), 1023L));
  return value < 0 ? (magnitude | 0x400) : magnitude;
}

}  // namespace

const ControlItem* ServoModel::Find(Item wanted) const {
  for (const ControlItem& entry : items) {
    if (entry.item == wanted) return &entry;
  }
  return nullptr;
}

const ControlItem* ServoModel::FindByName(std::string_view wanted) const {
  for (const ControlItem& entry : items) {
    if (entry.name == wanted) return &entry;
  }
  return nullptr;
}

const ControlItem& ServoModel::Get(Item wanted) const {
  const ControlItem* entry = Find(wanted);
  if (entry == nullptr) std::abort();  // a code path asked a model for an item it lacks
  return *entry;
}

const ServoModel* FindModel(std::string_view name) {
  for (const ServoModel* model : kModels) {
    if (model->name == name) return model;
  }
  return nullptr;
}

const ServoModel* FindModelByNumber(Protocol protocol, std::uint16_t number) {
  for (const ServoModel* model : kModels) {
    if (model->protocol == protocol && model->model_number == number) return model;
  }
  return nullptr;
}

std::span<const ServoModel* const> AllModels() { return kModels; }

std::string_view UnitName(Unit unit) {
  switch (unit) {
    case Unit::kRaw:
      return "";
    case Unit::kPosition:
      return "rad";
    case Unit::kSpeed:
      return "rad/s";
    case Unit::kLoad:
      return "fraction";
    case Unit::kVoltage:
      return "V";
    case Unit::kTemperature:
      return "degC";
    case Unit::kReturnDelay:
      return "us";
    case Unit::kBaudRate:
      return "bit/s";
  }
  return "";
}

double SpeedRawToRadPerSecond(const ServoModel& model, std::uint32_t raw) {
  const double units = model.protocol == Protocol::kV1 ? SignMagnitude(raw) : SignExtend(raw, 4);
  return units * model.speed_rpm_per_unit * kRadPerSecondPerRpm;
}

std::uint32_t RadPerSecondToSpeedRaw(const ServoModel& model, double rad_per_s) {
  if (!(rad_per_s > 0)) return 0;
  const double units = rad_per_s / kRadPerSecondPerRpm / model.speed_rpm_per_unit;
  const double max_units = model.protocol == Protocol::kV1 ? 1023 : 32767;
  return static_cast<std::uint32_t>(std::clamp(std::round(units), 1.0, max_units));
}

std::uint32_t RadPerSecondToPresentSpeedRaw(const ServoModel& model, double rad_per_s) {
  const double units = rad_per_s / kRadPerSecondPerRpm / model.speed_rpm_per_unit;
  if (model.protocol == Protocol::kV1) return ToSignMagnitude(units);
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(units)));
}

double LoadRawToFraction(const ServoModel& model, std::uint32_t raw) {
  const double units = model.protocol == Protocol::kV1 ? SignMagnitude(raw) : SignExtend(raw, 2);
  return std::clamp(units / 1000.0, -1.0, 1.0);  // 0.1 % per unit
}

std::uint32_t FractionToLoadRaw(const ServoModel& model, double fraction) {
  const double units = std::clamp(fraction, -1.0, 1.0) * 1000.0;
  if (model.protocol == Protocol::kV1) return ToSignMagnitude(units);
  return static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(units)));
}

RawRange AcceptedRange(const ServoModel& model, const ControlItem& item) {
  const bool v2 = model.protocol == Protocol::kV2;
  const std::uint32_t last_tick = static_cast<std::uint32_t>(model.position_ticks - 1);
  switch (item.item) {
    case Item::kId:
      return {0, 252};  // 253 is reserved, 254 the broadcast id
    case Item::kBaudRate:
      return {0, v2 ? static_cast<std::uint32_t>(std::size(kV2Bauds) - 1) : 252};
    case Item::kReturnDelayTime:
      return {0, 254};
    case Item::kMinPositionLimit:
    case Item::kMaxPositionLimit:
    case Item::kGoalPosition:
      return {0, last_tick};
    case Item::kTemperatureLimit:
      return {0, v2 ? 100u : 99u};
    case Item::kMinVoltageLimit:
    case Item::kMaxVoltageLimit:
      return {v2 ? 95u : 50u, 160};  // 9.5 / 5.0 … 16.0 V
    case Item::kStatusReturnLevel:
      return {0, 2};
    case Item::kTorqueEnable:
    case Item::kLed:
      return {0, 1};
    case Item::kMovingSpeed:
      return {0, v2 ? 32767u : 1023u};
    default:
      return {0, item.size >= 4 ? 0xFFFFFFFFu : (1u << (8 * item.size)) - 1};
  }
}

bool IsPersistent(const ServoModel& model, const ControlItem& item) {
  return item.address < model.Get(Item::kTorqueEnable).address;
}

std::optional<std::uint32_t> BaudCodeToBps(Protocol protocol, std::uint32_t code) {
  if (protocol == Protocol::kV2) {
    if (code >= std::size(kV2Bauds)) return std::nullopt;
    return kV2Bauds[code];
  }
  if (code < 250) return 2000000 / (code + 1);
  constexpr std::uint32_t kHigh[] = {2250000, 2500000, 3000000};
  if (code <= 252) return kHigh[code - 250];
  return std::nullopt;
}

std::optional<std::uint32_t> BpsToBaudCode(Protocol protocol, std::uint32_t bps) {
  std::optional<std::uint32_t> best;
  double best_error = 0.03;  // UARTs tolerate about 3 % rate mismatch
  for (std::uint32_t code = 0; code < 253; ++code) {
    const std::optional<std::uint32_t> rate = BaudCodeToBps(protocol, code);
    if (!rate) continue;
    const double error = std::abs(static_cast<double>(*rate) - bps) / bps;
    if (error <= best_error) {
      best_error = error;
      best = code;
    }
  }
  return best;
}

std::span<const std::uint32_t> StandardBaudRates(Protocol protocol) {
  if (protocol == Protocol::kV1) return kV1Bauds;
  return kV2Bauds;
}

double RawToUnits(const ServoModel& model, const ControlItem& item, std::uint32_t raw) {
  switch (item.unit) {
    case Unit::kRaw:
      return raw;
    case Unit::kPosition:
      return (model.protocol == Protocol::kV2 ? SignExtend(raw, item.size) : raw) *
             model.radians_per_tick();
    case Unit::kSpeed:
      return SpeedRawToRadPerSecond(model, raw);
    case Unit::kLoad:
      return LoadRawToFraction(model, raw);
    case Unit::kVoltage:
      return raw * 0.1;
    case Unit::kTemperature:
      return raw;
    case Unit::kReturnDelay:
      return raw * 2.0;
    case Unit::kBaudRate:
      return BaudCodeToBps(model.protocol, raw).value_or(0);
  }
  return raw;
}

std::optional<std::uint32_t> UnitsToRaw(const ServoModel& model, const ControlItem& item,
                                        double value) {
  if (!std::isfinite(value)) return std::nullopt;
  double raw = value;
  switch (item.unit) {
    case Unit::kRaw:
    case Unit::kTemperature:
      break;
    case Unit::kPosition:
      raw = value / model.radians_per_tick();
      break;
    case Unit::kSpeed:
      return RadPerSecondToSpeedRaw(model, value);
    case Unit::kLoad:
      return FractionToLoadRaw(model, value);
    case Unit::kVoltage:
      raw = value * 10.0;
      break;
    case Unit::kReturnDelay:
      raw = value / 2.0;
      break;
    case Unit::kBaudRate:
      return BpsToBaudCode(model.protocol, static_cast<std::uint32_t>(value));
  }
  const double max_raw = item.size >= 4 ? 4294967295.0 : (1u << (8 * item.size)) - 1.0;
  raw = std::round(raw);
  if (raw < 0 || raw > max_raw) return std::nullopt;
  return static_cast<std::uint32_t>(raw);
}

}  // namespace handpick::hardware::dynamixel
