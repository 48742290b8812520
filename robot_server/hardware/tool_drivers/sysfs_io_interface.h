// The few file operations sysfs PWM needs, behind an interface so tests can watch the order
// of writes on a fake tree.
#pragma once

#include <string>
#include <string_view>

namespace handpick::hardware {

class SysfsIoInterface {
 public:
  virtual ~SysfsIoInterface() = default;
  // Writes `value` to the attribute file at `path` (replacing its contents). On failure
  // returns false and sets *error to what failed, naming the path.
  virtual bool Write(const std::string& path, std::string_view value, std::string* error) = 0;
  // Whether a file or directory exists at `path`.
  virtual bool Exists(const std::string& path) const = 0;
};

// The real files: open, write, close with POSIX calls (no allocation on success).
class PosixSysfsIo final : public SysfsIoInterface {
 public:
  bool Write(const std::string& path, std::string_view value, std::string* error) override;
  bool Exists(const std::string& path) const override;
};

}  // namespace handpick::hardware
