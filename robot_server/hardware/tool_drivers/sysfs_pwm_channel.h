// One channel of a Linux sysfs PWM chip: <root>/class/pwm/pwmchipN/pwmM, times in nanoseconds.
//
// Start(): export M (unless already exported), duty_cycle 0, period, duty_cycle, enable 1 —
// enable last, and duty 0 first so neither write ever sees duty > period. Stop(): enable 0,
// then unexport when this object exported it.
#pragma once

#include <cstdint>
#include <string>

#include "robot_server/hardware/tool_drivers/sysfs_io_interface.h"

namespace handpick::hardware {

class SysfsPwmChannel {
 public:
  // `io` must outlive the channel; `config_field` names the servo's config (e.g.
  // "tools.gripper") in error messages.
  SysfsPwmChannel(SysfsIoInterface* io, const std::string& sysfs_root, std::uint32_t chip,
                  std::uint32_t channel, std::string config_field);
  ~SysfsPwmChannel();

  bool Start(std::int64_t period_ns, std::int64_t duty_ns);
  // New duty cycle, nanoseconds; does not allocate on success.
  bool SetDuty(std::int64_t duty_ns);
  void Stop();
  const std::string& last_error() const { return error_; }
  const std::string& channel_dir() const { return channel_dir_; }

 private:
  bool WriteNumber(const std::string& path, std::int64_t value);
  bool Export();
  bool Fail(std::string text);

  SysfsIoInterface* io_;
  std::string chip_dir_;
  std::string channel_dir_;
  std::string channel_number_;
  std::string duty_path_;
  std::string config_field_;
  bool exported_by_us_ = false;
  bool started_ = false;
  std::string error_;
};

}  // namespace handpick::hardware
