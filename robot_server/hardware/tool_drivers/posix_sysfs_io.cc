#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "robot_server/hardware/tool_drivers/sysfs_io_interface.h"

namespace handpick::hardware {

bool PosixSysfsIo::Write(const std::string& path, std::string_view value, std::string* error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) {
    *error = "cannot open " + path + " for writing: " + std::strerror(errno) +
             " (is the PWM channel exported and the user in the gpio/pwm group?)";
    return false;
  }
  const ssize_t written = ::write(fd, value.data(), value.size());
  const int write_errno = errno;
  ::close(fd);
  if (written != static_cast<ssize_t>(value.size())) {
    *error = "cannot write \"" + std::string(value) + "\" to " + path + ": " +
             (written < 0 ? std::strerror(write_errno) : "short write");
    return false;
  }
  return true;
}

bool PosixSysfsIo::Exists(const std::string& path) const {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

}  // namespace handpick::hardware
