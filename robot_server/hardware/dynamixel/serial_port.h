// POSIX serial port for a Dynamixel bus: raw 8N1, any baud rate up to 4.5 Mbit/s (termios2),
// exclusive open, low-latency mode, and a warning when an FTDI latency timer slows replies.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "robot_server/hardware/dynamixel/transport_interface.h"

namespace handpick::hardware::dynamixel {

struct SerialOptions {
  std::string device = "/dev/ttyUSB0";
  std::uint32_t baud = 1000000;         // bit/s
  bool exclusive = true;                // TIOCEXCL: no second process on the same bus
  bool low_latency = true;              // ASYNC_LOW_LATENCY where the driver supports it
  int warn_latency_timer_above_ms = 1;  // FTDI latency timer threshold for a warning
  std::string sysfs_root = "/sys";      // replaceable for tests
};

class SerialPort final : public TransportInterface {
 public:
  explicit SerialPort(SerialOptions options);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  IoStatus Open() override;
  void Close() override;
  bool is_open() const override { return fd_ >= 0; }
  IoStatus Write(std::span<const std::uint8_t> bytes) override;
  IoStatus Read(std::span<std::uint8_t> out, Clock::time_point deadline,
                std::size_t* received) override;
  void DiscardInput() override;
  std::uint32_t baud() const override { return options_.baud; }
  std::string_view name() const override { return name_; }
  std::string_view last_error() const override { return error_.data(); }

 private:
  IoStatus Fail(const char* what, int error_number);
  IoStatus Configure();
  void WarnAboutLatencyTimer() const;

  SerialOptions options_;
  std::string name_;
  int fd_ = -1;
  std::array<char, 384> error_{};  // fixed so that a failure on the hot path does not allocate
};

// The FTDI latency timer of `device` in ms (sysfs), or nullopt when it has none.
std::optional<int> ReadLatencyTimerMs(const std::string& device, const std::string& sysfs_root);

// Sets `baud` exactly with termios2/BOTHER (kept apart from <termios.h>); returns errno or 0.
int SetExactBaudRate(int fd, std::uint32_t baud);

}  // namespace handpick::hardware::dynamixel
