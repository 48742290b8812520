// The end-effector's actuators behind one small interface: gripper and wrist twist (LDX-335MG
// PWM servos) and the stalk cutter (GA12-N20 motor switched by a MOSFET).
//
// Lifecycle: Open() claims the outputs and drives both servos to their initial angles;
// Close() switches the cutter off and releases everything. Commands are accepted only while
// open. The cutter never runs longer than tools.cutter_max_on_s: Update(now) must be called
// periodically (every control cycle) and switches it off at the deadline. Every call returns a
// status and never throws; commands and Update do not allocate.
#pragma once

#include <chrono>
#include <cstdint>
#include <string_view>

namespace handpick::hardware {

using ToolClock = std::chrono::steady_clock;

enum class ToolStatus : std::uint8_t {
  kOk,
  kWrongState,       // not open (or already open)
  kInvalidArgument,  // NaN angle, or an angle outside the servo's configured range
  kIoError,          // an output could not be written; last_error() says which and why
  kCutterTimeLimit,  // the cutter reached its maximum on-time and was switched off
};

// Readable text for a status, e.g. "cutter time limit".
std::string_view ToolStatusName(ToolStatus status);

// What the simulated backend models of the tools' physical state.
struct SimulatedTools {
  double gripper_deg = 0;
  double wrist_twist_deg = 0;
  double cutter_speed_fraction = 0;  // 0 = still, 1 = full speed
};

// Readback of the tool drivers.
struct ToolsState {
  bool open = false;
  double gripper_command_deg = 0;
  double wrist_twist_command_deg = 0;
  double gripper_pulse_us = 0;  // pulse width being output
  double wrist_twist_pulse_us = 0;
  bool cutter_on = false;            // the MOSFET output is switched on
  bool cutter_time_limited = false;  // switched off by the time limit; SetCutter(false) clears
  ToolClock::time_point cutter_deadline{};  // valid while cutter_on
  bool has_simulation = false;              // `simulated` is filled (sim backend)
  SimulatedTools simulated;
};

class ToolDriversInterface {
 public:
  virtual ~ToolDriversInterface() = default;

  // Claims the outputs, enables both PWM channels at their initial angles, cutter off.
  virtual ToolStatus Open(ToolClock::time_point now) = 0;
  // Gripper servo angle, degrees within tools.gripper.[min_deg, max_deg].
  virtual ToolStatus SetGripperAngle(double deg) = 0;
  // Wrist twist servo angle, degrees within tools.wrist_twist.[min_deg, max_deg].
  virtual ToolStatus SetWristTwistAngle(double deg) = 0;
  // Cutter on (deadline = now + cutter_max_on_s; a repeated on keeps the first deadline) or
  // off. After the time limit tripped, on is refused with kCutterTimeLimit until an off.
  virtual ToolStatus SetCutter(bool on, ToolClock::time_point now) = 0;
  // Enforces the cutter deadline (kCutterTimeLimit when it switched the cutter off in this
  // call) and advances the simulation.
  virtual ToolStatus Update(ToolClock::time_point now) = 0;
  // Cutter off, PWM disabled and released. Safe to call twice.
  virtual void Close() = 0;

  virtual ToolsState state() const = 0;
  // The last failure's text (what, which path or line, what to do); empty after success.
  virtual std::string_view last_error() const = 0;
  // Backend name for logs: "sim" or "linux".
  virtual std::string_view name() const = 0;
};

}  // namespace handpick::hardware
