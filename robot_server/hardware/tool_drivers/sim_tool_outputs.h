// Simulated tool outputs: the two LDX-335MG servos slew toward their commanded angle at their
// rated speed, and the cutter motor spins up and down linearly. Faults can be injected.
#pragma once

#include <optional>
#include <string>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/tool_drivers/pwm_servo_mapping.h"
#include "robot_server/hardware/tool_drivers/tool_outputs_interface.h"

namespace handpick::hardware {

// Faults of the simulated tools.
struct SimToolFaults {
  bool gripper_stuck = false;      // the gripper does not move (jammed on a branch)
  bool wrist_twist_stuck = false;  // the twist servo does not move
  bool cutter_jammed = false;      // the cutter motor is powered but does not turn
  bool outputs_fail = false;       // every output write fails (driver lost)
};

class SimToolOutputs final : public ToolOutputsInterface {
 public:
  explicit SimToolOutputs(const config::ToolDriversConfig& config);

  bool Open(double gripper_pulse_us, double wrist_twist_pulse_us) override;
  bool WritePulse(ToolServo servo, double pulse_us) override;
  bool WriteCutter(bool on) override;
  void Update(ToolClock::time_point now) override;
  void Close() override;
  std::optional<SimulatedTools> Simulated() const override { return simulated_; }
  std::string_view last_error() const override { return last_error_; }

  void SetFaults(const SimToolFaults& faults) { faults_ = faults; }

 private:
  struct SimServo {
    PwmServoMapping mapping;
    double speed_deg_s;
    double target_deg = 0;
  };
  bool Refused();
  static double Slew(double from, double to, double max_step);

  SimServo servos_[2];
  double cutter_rate_per_s_;  // speed fraction gained or lost per second
  bool cutter_powered_ = false;
  bool open_ = false;
  std::optional<ToolClock::time_point> last_update_;
  SimulatedTools simulated_;
  SimToolFaults faults_;
  std::string_view last_error_;
};

}  // namespace handpick::hardware
