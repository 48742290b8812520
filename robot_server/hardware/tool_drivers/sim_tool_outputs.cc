#include "robot_server/hardware/tool_drivers/sim_tool_outputs.h"

#include <algorithm>
#include <limits>

namespace handpick::hardware {
namespace {

double DegPerSecond(const config::PwmServoConfig& servo) {
  return 60.0 / servo.seconds_per_60deg();
}

}  // namespace

SimToolOutputs::SimToolOutputs(const config::ToolDriversConfig& config)
    : servos_{{PwmServoMapping(config.gripper()), DegPerSecond(config.gripper())},
              {PwmServoMapping(config.wrist_twist()), DegPerSecond(config.wrist_twist())}},
      cutter_rate_per_s_(config.cutter_spin_up_s() > 0 ? 1.0 / config.cutter_spin_up_s()
                                                       : std::numeric_limits<double>::infinity()) {}

bool SimToolOutputs::Refused() {
  if (!faults_.outputs_fail) return false;
  last_error_ = "simulated tool output failure (fault injection)";
  return true;
}

bool SimToolOutputs::Open(double gripper_pulse_us, double wrist_twist_pulse_us) {
  if (Refused()) return false;
  // A PWM servo jumps to its first pulse at power-up; model it as already there.
  servos_[0].target_deg = servos_[0].mapping.AngleForPulse(gripper_pulse_us);
  servos_[1].target_deg = servos_[1].mapping.AngleForPulse(wrist_twist_pulse_us);
  simulated_.gripper_deg = servos_[0].target_deg;
  simulated_.wrist_twist_deg = servos_[1].target_deg;
  open_ = true;
  last_update_.reset();
  return true;
}

bool SimToolOutputs::WritePulse(ToolServo servo, double pulse_us) {
  if (Refused()) return false;
  SimServo& sim = servos_[static_cast<std::size_t>(servo)];
  sim.target_deg = sim.mapping.AngleForPulse(pulse_us);
  return true;
}

bool SimToolOutputs::WriteCutter(bool on) {
  if (Refused()) return false;
  cutter_powered_ = on;
  return true;
}

double SimToolOutputs::Slew(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

void SimToolOutputs::Update(ToolClock::time_point now) {
  const double dt_s =
      last_update_ ? std::chrono::duration<double>(now - *last_update_).count() : 0.0;
  last_update_ = now;
  if (!open_ || dt_s <= 0) return;
  if (!faults_.gripper_stuck) {
    simulated_.gripper_deg =
        Slew(simulated_.gripper_deg, servos_[0].target_deg, servos_[0].speed_deg_s * dt_s);
  }
  if (!faults_.wrist_twist_stuck) {
    simulated_.wrist_twist_deg =
        Slew(simulated_.wrist_twist_deg, servos_[1].target_deg, servos_[1].speed_deg_s * dt_s);
  }
  const double spin_target = cutter_powered_ && !faults_.cutter_jammed ? 1.0 : 0.0;
  simulated_.cutter_speed_fraction =
      Slew(simulated_.cutter_speed_fraction, spin_target, cutter_rate_per_s_ * dt_s);
}

void SimToolOutputs::Close() {
  cutter_powered_ = false;
  simulated_.cutter_speed_fraction = 0;
  open_ = false;
}

}  // namespace handpick::hardware
