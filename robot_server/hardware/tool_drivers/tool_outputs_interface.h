// The raw outputs under the tool drivers: two PWM pulse widths and one on/off line. Backends
// implement only this; range checks, lifecycle and the cutter time limit live in ToolDrivers.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "robot_server/hardware/tool_drivers/tool_drivers_interface.h"

namespace handpick::hardware {

enum class ToolServo : std::uint8_t { kGripper = 0, kWristTwist = 1 };

// Readable name of a tool servo ("gripper", "wrist_twist").
constexpr std::string_view ToolServoName(ToolServo servo) {
  return servo == ToolServo::kGripper ? "gripper" : "wrist_twist";
}

class ToolOutputsInterface {
 public:
  virtual ~ToolOutputsInterface() = default;

  // Claims the outputs and starts both PWM channels at the given pulse widths (µs).
  virtual bool Open(double gripper_pulse_us, double wrist_twist_pulse_us) = 0;
  // New pulse width of one channel, microseconds.
  virtual bool WritePulse(ToolServo servo, double pulse_us) = 0;
  // Switches the cutter motor on or off (logical level: true = running).
  virtual bool WriteCutter(bool on) = 0;
  // Advances whatever the backend models; real outputs do nothing.
  virtual void Update(ToolClock::time_point /*now*/) {}
  // Cutter off, channels disabled and released.
  virtual void Close() = 0;
  // Modelled physical state, for the simulated backend only.
  virtual std::optional<SimulatedTools> Simulated() const { return std::nullopt; }
  // What the last failed call could not do, naming the path or line.
  virtual std::string_view last_error() const = 0;
};

}  // namespace handpick::hardware
