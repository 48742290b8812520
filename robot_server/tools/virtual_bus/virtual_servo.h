// One emulated Dynamixel servo: its control table as bytes (laid out by the model's data
// table), motion toward the goal at the moving speed, a gravity-like load, heating under load,
// and injectable faults. Used by the virtual bus; it knows nothing of frames or ptys.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "robot_server/hardware/dynamixel/control_table.h"

namespace handpick::hardware::dynamixel {

// Faults injected into one servo.
struct ServoFaults {
  bool silent = false;               // never replies (and breaks bulk/sync read chains)
  bool wrong_id = false;             // replies carry another id
  bool overload = false;             // overload error bit in every reply
  bool overheat = false;             // overheating error bit, temperature pinned above the limit
  std::uint32_t extra_delay_us = 0;  // added to the return delay
  bool unplugged = false;            // not on the line: hears and answers nothing
  // Reading faults, applied to the present position a reply reports (the checksum is computed
  // afterwards, so they pass it like bit flips that cancel out):
  std::int32_t jump_ticks = 0;       // added to the next reading only, then cleared
  bool reversed_reading = false;     // the reading moves against the motion (broken feedback)
  double reversed_around_ticks = 0;  // where the reversed reading mirrors the true position
};

class VirtualServo {
 public:
  VirtualServo(const ServoModel& model, std::uint8_t id);

  const ServoModel& model() const { return *model_; }
  Protocol protocol() const { return model_->protocol; }
  std::uint8_t id() const { return static_cast<std::uint8_t>(Get(Item::kId)); }
  std::uint32_t return_delay_us() const { return 2 * Get(Item::kReturnDelayTime); }
  std::uint32_t status_return_level() const { return Get(Item::kStatusReturnLevel); }

  // Copies `length` bytes at `address`; false when the range leaves the table.
  bool Read(std::uint16_t address, std::uint16_t length, std::span<std::uint8_t> out) const;
  // Writes `data` at `address`; returns the status error byte (0 = accepted).
  std::uint8_t Write(std::uint16_t address, std::span<const std::uint8_t> data);
  // Applies the reading faults to `data`, the bytes of `length` read at `address`.
  void FalsifyReading(std::uint16_t address, std::uint16_t length, std::span<std::uint8_t> data);
  // Starts (or stops) reporting the position mirrored around where the servo stands now.
  void SetReversedReading(bool on);
  // Error byte of a reply: the instruction's own error or'ed with the hardware alarms.
  std::uint8_t StatusError(std::uint8_t instruction_error) const;
  // The gravity part of the load from now on (signed fraction, the servo's own sense), as the
  // arm the servo carries sets it; without, a generic sine of the horn angle.
  void SetGravityLoad(double load) {
    gravity_load_ = load;
    has_gravity_load_ = true;
  }
  // Advances motion, load and temperature by `dt_s` seconds.
  void Advance(double dt_s);
  // Power cycle: RAM items back to their initial values (torque off).
  void Reboot();
  // A person turns the horn by hand to `ticks` (only possible with torque off): false, and
  // nothing moves, while the servo holds its position.
  bool MoveByHand(double ticks);
  // The line rate this servo's baud_rate item selects, bit/s (0 when the code is invalid).
  std::uint32_t baud_bps() const;

  ServoFaults& faults() { return faults_; }
  const ServoFaults& faults() const { return faults_; }
  double position_ticks() const { return position_ticks_; }
  double temperature_c() const { return temperature_c_; }
  std::uint32_t Get(Item item) const;
  void Set(Item item, std::uint32_t value);

 private:
  std::uint8_t HardwareAlarms() const;  // in 1.0 error-bit form
  void Publish();
  static constexpr std::size_t kTableBytes = 256;

  const ServoModel* model_;
  std::array<std::uint8_t, kTableBytes> memory_{};
  double position_ticks_ = 0;
  double speed_rad_s_ = 0;
  double load_ = 0;
  double gravity_load_ = 0;
  bool has_gravity_load_ = false;
  double temperature_c_ = 30;
  ServoFaults faults_;
};

}  // namespace handpick::hardware::dynamixel
