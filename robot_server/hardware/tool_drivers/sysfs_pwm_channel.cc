#include "robot_server/hardware/tool_drivers/sysfs_pwm_channel.h"

#include <charconv>
#include <chrono>
#include <thread>

namespace handpick::hardware {
namespace {

// How long the kernel (and udev, for permissions) may take to create pwmM after export.
constexpr auto kExportWait = std::chrono::milliseconds(500);
constexpr auto kExportPoll = std::chrono::milliseconds(5);

}  // namespace

SysfsPwmChannel::SysfsPwmChannel(SysfsIoInterface* io, const std::string& sysfs_root,
                                 std::uint32_t chip, std::uint32_t channel,
                                 std::string config_field)
    : io_(io),
      chip_dir_(sysfs_root + "/class/pwm/pwmchip" + std::to_string(chip)),
      channel_dir_(chip_dir_ + "/pwm" + std::to_string(channel)),
      channel_number_(std::to_string(channel)),
      duty_path_(channel_dir_ + "/duty_cycle"),
      config_field_(std::move(config_field)) {}

SysfsPwmChannel::~SysfsPwmChannel() { Stop(); }

bool SysfsPwmChannel::Fail(std::string text) {
  error_ = std::move(text);
  return false;
}

bool SysfsPwmChannel::WriteNumber(const std::string& path, std::int64_t value) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), value).ptr;
  return io_->Write(path, std::string_view(buffer, end - buffer), &error_);
}

bool SysfsPwmChannel::Export() {
  if (io_->Exists(channel_dir_)) return true;
  if (!io_->Write(chip_dir_ + "/export", channel_number_, &error_)) return false;
  exported_by_us_ = true;
  const auto give_up = std::chrono::steady_clock::now() + kExportWait;
  while (!io_->Exists(channel_dir_ + "/enable")) {
    if (std::chrono::steady_clock::now() > give_up) {
      return Fail("exported " + channel_number_ + " on " + chip_dir_ + " but " + channel_dir_ +
                  " did not appear; check the kernel log and " + config_field_ + ".pwm_channel");
    }
    std::this_thread::sleep_for(kExportPoll);
  }
  return true;
}

bool SysfsPwmChannel::Start(std::int64_t period_ns, std::int64_t duty_ns) {
  if (!io_->Exists(chip_dir_)) {
    return Fail("PWM chip " + chip_dir_ + " does not exist: enable the board's PWM (e.g. " +
                "dtoverlay=pwm-2chan on a Raspberry Pi) or correct " + config_field_ + ".pwm_chip");
  }
  if (!Export()) return false;
  started_ = true;
  return WriteNumber(duty_path_, 0) && WriteNumber(channel_dir_ + "/period", period_ns) &&
         WriteNumber(duty_path_, duty_ns) && WriteNumber(channel_dir_ + "/enable", 1);
}

bool SysfsPwmChannel::SetDuty(std::int64_t duty_ns) { return WriteNumber(duty_path_, duty_ns); }

void SysfsPwmChannel::Stop() {
  if (started_) WriteNumber(channel_dir_ + "/enable", 0);
  if (exported_by_us_) io_->Write(chip_dir_ + "/unexport", channel_number_, &error_);
  started_ = false;
  exported_by_us_ = false;
}

}  // namespace handpick::hardware
