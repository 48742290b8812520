#include "robot_server/hardware/tool_drivers/linux_tool_outputs.h"

#include <cmath>

namespace handpick::hardware {
namespace {

std::int64_t Nanoseconds(double microseconds) { return std::llround(microseconds * 1000.0); }

}  // namespace

LinuxToolOutputs::LinuxToolOutputs(const config::ToolDriversConfig& config, SysfsIoInterface* io,
                                   std::unique_ptr<GpioLineInterface> cutter_line)
    : period_ns_{Nanoseconds(config.gripper().period_us()),
                 Nanoseconds(config.wrist_twist().period_us())},
      channels_{{io, config.sysfs_root(), config.gripper().pwm_chip(),
                 config.gripper().pwm_channel(), "tools.gripper"},
                {io, config.sysfs_root(), config.wrist_twist().pwm_chip(),
                 config.wrist_twist().pwm_channel(), "tools.wrist_twist"}},
      cutter_line_(std::move(cutter_line)),
      cutter_active_high_(config.cutter_active_high()) {}

LinuxToolOutputs::~LinuxToolOutputs() { Close(); }

bool LinuxToolOutputs::ChannelFailed(const SysfsPwmChannel& channel) {
  error_ = channel.last_error();
  return false;
}

bool LinuxToolOutputs::Open(double gripper_pulse_us, double wrist_twist_pulse_us) {
  const double pulses_us[2] = {gripper_pulse_us, wrist_twist_pulse_us};
  for (int i = 0; i < 2; ++i) {
    if (!channels_[i].Start(period_ns_[i], Nanoseconds(pulses_us[i]))) {
      const bool failed = ChannelFailed(channels_[i]);
      for (auto& channel : channels_) channel.Stop();
      return failed;
    }
  }
  open_ = true;
  return true;
}

bool LinuxToolOutputs::WritePulse(ToolServo servo, double pulse_us) {
  SysfsPwmChannel& channel = channels_[static_cast<std::size_t>(servo)];
  return channel.SetDuty(Nanoseconds(pulse_us)) || ChannelFailed(channel);
}

bool LinuxToolOutputs::WriteCutter(bool on) {
  if (cutter_line_->SetValue(on == cutter_active_high_)) return true;
  error_ = cutter_line_->last_error();
  return false;
}

void LinuxToolOutputs::Close() {
  if (!open_) return;
  WriteCutter(false);
  for (auto& channel : channels_) channel.Stop();
  open_ = false;
}

}  // namespace handpick::hardware
