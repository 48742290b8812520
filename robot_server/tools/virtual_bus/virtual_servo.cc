#include "robot_server/tools/virtual_bus/virtual_servo.h"

#include <algorithm>
#include <cmath>

namespace handpick::hardware::dynamixel {
namespace {

constexpr double kAmbientC = 30;
constexpr double kFullLoadRiseC = 45;  // steady-state rise at 100 % load
constexpr double kThermalTimeConstantS = 60;
constexpr double kGravityLoad = 0.3;  // load fraction with the link horizontal
constexpr double kMotionLoad = 0.08;  // friction while moving

bool Overlaps(const ControlItem& item, std::uint16_t address, std::size_t length) {
  return item.address < address + length && address < item.address + item.size;
}

}  // namespace

VirtualServo::VirtualServo(const ServoModel& model, std::uint8_t id) : model_(&model) {
  for (const ControlItem& item : model.items) {
    WriteLe(static_cast<std::uint32_t>(item.initial), item.size, memory_.data() + item.address);
  }
  Set(Item::kId, id);
  position_ticks_ = Get(Item::kPresentPosition);
  Publish();
}

void VirtualServo::Reboot() {
  const std::uint16_t ram_start = model_->protocol == Protocol::kV2 ? 64 : 24;
  for (const ControlItem& item : model_->items) {
    if (item.address >= ram_start) {
      WriteLe(static_cast<std::uint32_t>(item.initial), item.size, memory_.data() + item.address);
    }
  }
  Set(Item::kGoalPosition, static_cast<std::uint32_t>(std::lround(position_ticks_)));
  Publish();
}

bool VirtualServo::MoveByHand(double ticks) {
  if (Get(Item::kTorqueEnable) != 0) return false;
  position_ticks_ = std::clamp(ticks, 0.0, model_->position_ticks - 1.0);
  Publish();
  return true;
}

std::uint32_t VirtualServo::baud_bps() const {
  return BaudCodeToBps(protocol(), Get(Item::kBaudRate)).value_or(0);
}

std::uint32_t VirtualServo::Get(Item item) const {
  const ControlItem* entry = model_->Find(item);
  if (entry == nullptr) return 0;
  return ReadLe(std::span<const std::uint8_t>(memory_).subspan(entry->address), entry->size);
}

void VirtualServo::Set(Item item, std::uint32_t value) {
  const ControlItem* entry = model_->Find(item);
  if (entry != nullptr) WriteLe(value, entry->size, memory_.data() + entry->address);
}

bool VirtualServo::Read(std::uint16_t address, std::uint16_t length,
                        std::span<std::uint8_t> out) const {
  if (address + length > kTableBytes || length > out.size()) return false;
  std::copy_n(memory_.begin() + address, length, out.begin());
  return true;
}

void VirtualServo::FalsifyReading(std::uint16_t address, std::uint16_t length,
                                  std::span<std::uint8_t> data) {
  const ControlItem* item = model_->Find(Item::kPresentPosition);
  if (item == nullptr || item->address < address || item->address + item->size > address + length ||
      (faults_.jump_ticks == 0 && !faults_.reversed_reading)) {
    return;
  }
  double reported = position_ticks_;
  if (faults_.reversed_reading) reported = 2 * faults_.reversed_around_ticks - reported;
  reported += faults_.jump_ticks;
  faults_.jump_ticks = 0;
  const double last = model_->position_ticks - 1;
  WriteLe(static_cast<std::uint32_t>(std::lround(std::clamp(reported, 0.0, last))), item->size,
          data.data() + (item->address - address));
}

void VirtualServo::SetReversedReading(bool on) {
  faults_.reversed_reading = on;
  faults_.reversed_around_ticks = position_ticks_;
}

std::uint8_t VirtualServo::Write(std::uint16_t address, std::span<const std::uint8_t> data) {
  const std::uint8_t refused = protocol() == Protocol::kV1 ? 0x08 : 0x07;  // range / access error
  if (address + data.size() > kTableBytes) return refused;
  for (const ControlItem& item : model_->items) {
    if (item.access == Access::kRead && Overlaps(item, address, data.size())) return refused;
  }
  const bool eeprom = address < (protocol() == Protocol::kV2 ? 64 : 24);
  if (protocol() == Protocol::kV2 && eeprom && Get(Item::kTorqueEnable) != 0) return refused;
  std::copy(data.begin(), data.end(), memory_.begin() + address);
  return 0;
}

std::uint8_t VirtualServo::HardwareAlarms() const {
  std::uint8_t bits = 0;
  if (faults_.overload) bits |= 0x20;
  if (faults_.overheat || temperature_c_ > Get(Item::kTemperatureLimit)) bits |= 0x04;
  return bits;
}

std::uint8_t VirtualServo::StatusError(std::uint8_t instruction_error) const {
  const std::uint8_t alarms = HardwareAlarms();
  if (protocol() == Protocol::kV1) return instruction_error | alarms;
  return instruction_error | (alarms != 0 ? 0x80 : 0);
}

void VirtualServo::Advance(double dt_s) {
  const bool torque = Get(Item::kTorqueEnable) != 0;
  const double goal = static_cast<double>(Get(Item::kGoalPosition));
  const std::uint32_t speed_raw = Get(Item::kMovingSpeed);
  const double speed = speed_raw == 0
                           ? model_->no_load_speed_rad_s
                           : std::min(std::abs(SpeedRawToRadPerSecond(*model_, speed_raw)),
                                      model_->no_load_speed_rad_s);
  const double before = position_ticks_;
  if (torque) {
    const double step = speed * dt_s / model_->radians_per_tick();
    position_ticks_ += std::clamp(goal - position_ticks_, -step, step);
  }
  speed_rad_s_ = dt_s > 0 ? (position_ticks_ - before) * model_->radians_per_tick() / dt_s : 0;
  const double angle =
      (position_ticks_ - model_->position_ticks / 2.0) * model_->radians_per_tick();
  const double gravity = has_gravity_load_ ? gravity_load_ : kGravityLoad * std::sin(angle);
  load_ =
      torque ? gravity + kMotionLoad * (speed_rad_s_ > 0) - kMotionLoad * (speed_rad_s_ < 0) : 0;
  const double target_c = kAmbientC + kFullLoadRiseC * std::abs(load_);
  temperature_c_ += (target_c - temperature_c_) * std::min(1.0, dt_s / kThermalTimeConstantS);
  Publish();
}

void VirtualServo::Publish() {
  const double limit = Get(Item::kTemperatureLimit);
  const double shown_c = faults_.overheat ? std::max(temperature_c_, limit + 5) : temperature_c_;
  Set(Item::kPresentPosition, static_cast<std::uint32_t>(std::lround(position_ticks_)));
  Set(Item::kPresentSpeed, RadPerSecondToPresentSpeedRaw(*model_, speed_rad_s_));
  Set(Item::kPresentLoad, FractionToLoadRaw(*model_, load_));
  Set(Item::kPresentVoltage, 120);
  Set(Item::kPresentTemperature, static_cast<std::uint32_t>(std::lround(shown_c)));
  Set(Item::kMoving, std::abs(speed_rad_s_) > 1e-6 ? 1 : 0);
  if (protocol() == Protocol::kV2) Set(Item::kHardwareErrorStatus, HardwareAlarms());
}

}  // namespace handpick::hardware::dynamixel
