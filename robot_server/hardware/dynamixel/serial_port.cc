#include "robot_server/hardware/dynamixel/serial_port.h"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "shared/logging/logging.h"

namespace handpick::hardware::dynamixel {

SerialPort::SerialPort(SerialOptions options)
    : options_(std::move(options)), name_("dynamixel:" + options_.device) {}

SerialPort::~SerialPort() { Close(); }

IoStatus SerialPort::Fail(const char* what, int error_number) {
  std::snprintf(error_.data(), error_.size(), "%s on %s: %s%s", what, options_.device.c_str(),
                std::strerror(error_number),
                error_number == EACCES   ? " (add the user to group dialout)"
                : error_number == EBUSY  ? " (another program holds the port)"
                : error_number == ENOENT ? " (check the cable and --device)"
                                         : "");
  return IoStatus::kError;
}

IoStatus SerialPort::Open() {
  Close();
  fd_ = ::open(options_.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) return Fail("cannot open serial port", errno);
  if (options_.exclusive && ioctl(fd_, TIOCEXCL) != 0) {
    const int error_number = errno;
    Close();
    return Fail("cannot get exclusive access (TIOCEXCL)", error_number);
  }
  const IoStatus status = Configure();
  if (status != IoStatus::kOk) {
    Close();
    return status;
  }
  WarnAboutLatencyTimer();
  return IoStatus::kOk;
}

IoStatus SerialPort::Configure() {
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) return Fail("not a terminal (tcgetattr)", errno);
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (tcsetattr(fd_, TCSANOW, &tio) != 0) return Fail("cannot set raw mode", errno);
  if (const int error_number = SetExactBaudRate(fd_, options_.baud); error_number != 0) {
    return Fail("cannot set the baud rate (termios2 BOTHER)", error_number);
  }
  if (options_.low_latency) {
    serial_struct serial{};
    // Ptys and some USB drivers have no serial_struct: low latency is a best effort.
    if (ioctl(fd_, TIOCGSERIAL, &serial) == 0) {
      serial.flags |= ASYNC_LOW_LATENCY;
      ioctl(fd_, TIOCSSERIAL, &serial);
    }
  }
  tcflush(fd_, TCIOFLUSH);
  return IoStatus::kOk;
}

void SerialPort::WarnAboutLatencyTimer() const {
  const std::optional<int> latency_ms = ReadLatencyTimerMs(options_.device, options_.sysfs_root);
  if (latency_ms && *latency_ms > options_.warn_latency_timer_above_ms) {
    logging::Get("servo.serial")
        ->warn(
            "{}: the USB adapter's latency timer is {} ms, so every reply waits up to that long; "
            "set it to 1 ms: echo 1 | sudo tee {}/bus/usb-serial/devices/{}/latency_timer",
            options_.device, *latency_ms, options_.sysfs_root,
            std::filesystem::path(options_.device).filename().string());
  }
}

void SerialPort::Close() {
  if (fd_ < 0) return;
  if (options_.exclusive) ioctl(fd_, TIOCNXCL);  // a pty stays exclusive after close otherwise
  ::close(fd_);
  fd_ = -1;
}

IoStatus SerialPort::Write(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) return Fail("write to a closed port", EBADF);
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n > 0) {
      bytes = bytes.subspan(static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EAGAIN) {
      pollfd pfd{fd_, POLLOUT, 0};
      ::poll(&pfd, 1, 100);
    } else if (n < 0 && errno != EINTR) {
      return Fail("write failed", errno);
    }
  }
  return IoStatus::kOk;
}

IoStatus SerialPort::Read(std::span<std::uint8_t> out, Clock::time_point deadline,
                          std::size_t* received) {
  *received = 0;
  if (fd_ < 0) return Fail("read from a closed port", EBADF);
  for (;;) {
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n > 0) {
      *received = static_cast<std::size_t>(n);
      return IoStatus::kOk;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return Fail("read failed", errno);
    const auto left =
        std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now());
    if (left.count() <= 0) return IoStatus::kTimeout;
    const timespec timeout{0,
                           static_cast<long>(std::min<std::int64_t>(left.count(), 999999) * 1000)};
    pollfd pfd{fd_, POLLIN, 0};
    if (::ppoll(&pfd, 1, &timeout, nullptr) < 0 && errno != EINTR) {
      return Fail("poll failed", errno);
    }
    if (pfd.revents & (POLLERR | POLLNVAL)) return Fail("port error (unplugged?)", EIO);
  }
}

void SerialPort::DiscardInput() {
  if (fd_ >= 0) tcflush(fd_, TCIFLUSH);
}

std::optional<int> ReadLatencyTimerMs(const std::string& device, const std::string& sysfs_root) {
  std::error_code error;
  const std::filesystem::path resolved = std::filesystem::canonical(device, error);
  if (error) return std::nullopt;
  const std::filesystem::path timer = std::filesystem::path(sysfs_root) / "bus/usb-serial/devices" /
                                      resolved.filename() / "latency_timer";
  std::ifstream in(timer);
  int value = 0;
  if (!(in >> value)) return std::nullopt;
  return value;
}

}  // namespace handpick::hardware::dynamixel
