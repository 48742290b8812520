#include "robot_server/hardware/dynamixel/serial_device_check.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace handpick::hardware::dynamixel {

std::optional<std::string> SerialDeviceProblem(const std::string& device) {
  const std::string where = "serial device " + device;
  struct stat info {};
  if (::stat(device.c_str(), &info) != 0) {
    if (errno != ENOENT) return where + ": " + std::strerror(errno);
    return where +
           " does not exist: check that the USB adapter is plugged in and powered (ls "
           "/dev/ttyUSB* /dev/ttyACM* /dev/serial/by-id/), then set servo_bus.device or "
           "--device to it; the user needs the dialout group to open it (sudo usermod -aG "
           "dialout $USER, then log in again)";
  }
  if (!S_ISCHR(info.st_mode)) {
    return where +
           " is not a character device; set servo_bus.device or --device to the "
           "adapter (e.g. /dev/ttyUSB0)";
  }
  if (::access(device.c_str(), R_OK | W_OK) != 0) {
    return where + " exists but this user may not open it (" + std::strerror(errno) +
           "): add the user to the dialout group (sudo usermod -aG dialout $USER, then log in "
           "again)";
  }
  return std::nullopt;
}

}  // namespace handpick::hardware::dynamixel
