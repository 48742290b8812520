// The real tool outputs on a Linux board: gripper and wrist twist on sysfs PWM channels, the
// cutter's MOSFET on a GPIO line (character device).
#pragma once

#include <memory>
#include <string>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/tool_drivers/gpio_line_interface.h"
#include "robot_server/hardware/tool_drivers/sysfs_io_interface.h"
#include "robot_server/hardware/tool_drivers/sysfs_pwm_channel.h"
#include "robot_server/hardware/tool_drivers/tool_outputs_interface.h"

namespace handpick::hardware {

class LinuxToolOutputs final : public ToolOutputsInterface {
 public:
  // `io` must outlive this object; `cutter_line` is already requested as an output.
  LinuxToolOutputs(const config::ToolDriversConfig& config, SysfsIoInterface* io,
                   std::unique_ptr<GpioLineInterface> cutter_line);
  ~LinuxToolOutputs() override;

  bool Open(double gripper_pulse_us, double wrist_twist_pulse_us) override;
  bool WritePulse(ToolServo servo, double pulse_us) override;
  bool WriteCutter(bool on) override;
  void Close() override;
  std::string_view last_error() const override { return error_; }

 private:
  bool ChannelFailed(const SysfsPwmChannel& channel);

  std::int64_t period_ns_[2];
  SysfsPwmChannel channels_[2];
  std::unique_ptr<GpioLineInterface> cutter_line_;
  bool cutter_active_high_;
  bool open_ = false;
  std::string error_;  // assigned on failures only
};

}  // namespace handpick::hardware
