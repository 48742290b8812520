// The backend-independent part of the tool drivers: lifecycle, angle → pulse mapping with range
// checks, and the cutter's maximum on-time. Outputs come from a ToolOutputsInterface backend.
#pragma once

#include <memory>
#include <string_view>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/tool_drivers/pwm_servo_mapping.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_interface.h"
#include "robot_server/hardware/tool_drivers/tool_outputs_interface.h"

namespace handpick::hardware {

class ToolDrivers final : public ToolDriversInterface {
 public:
  // Throws std::invalid_argument listing ValidateToolDriversConfig's issues (start-up only).
  ToolDrivers(const config::ToolDriversConfig& config,
              std::unique_ptr<ToolOutputsInterface> outputs, std::string_view name);
  ~ToolDrivers() override;

  ToolStatus Open(ToolClock::time_point now) override;
  ToolStatus SetGripperAngle(double deg) override;
  ToolStatus SetWristTwistAngle(double deg) override;
  ToolStatus SetCutter(bool on, ToolClock::time_point now) override;
  ToolStatus Update(ToolClock::time_point now) override;
  void Close() override;
  ToolsState state() const override;
  std::string_view last_error() const override;
  std::string_view name() const override { return name_; }

 private:
  ToolStatus SetServoAngle(ToolServo servo, double deg);
  ToolStatus SwitchCutterOff();
  ToolStatus OutputFailed();
  ToolStatus DriverFailed(ToolStatus status, std::string_view text);
  void Succeeded();

  std::unique_ptr<ToolOutputsInterface> outputs_;
  std::string_view name_;
  PwmServoMapping gripper_;
  PwmServoMapping wrist_twist_;
  ToolClock::duration cutter_max_on_;
  double initial_gripper_deg_;
  double initial_wrist_twist_deg_;
  bool open_ = false;
  double command_deg_[2] = {0, 0};
  double pulse_us_[2] = {0, 0};
  bool cutter_on_ = false;
  bool cutter_time_limited_ = false;
  ToolClock::time_point cutter_deadline_{};
  // The last failure's text: the outputs' own message, or one of the driver's literals.
  bool error_from_outputs_ = false;
  std::string_view driver_error_;
};

}  // namespace handpick::hardware
