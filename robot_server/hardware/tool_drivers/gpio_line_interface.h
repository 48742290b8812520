// One GPIO output line, behind an interface so the cutter's driver can be tested with a mock.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace handpick::hardware {

class GpioLineInterface {
 public:
  virtual ~GpioLineInterface() = default;
  // Drives the line high (true) or low; false when the kernel refused.
  virtual bool SetValue(bool high) = 0;
  // What the last failed SetValue could not do, naming chip and line.
  virtual std::string_view last_error() const = 0;
};

// Requests `line` of the GPIO character device `chip_path` (e.g. /dev/gpiochip0) as an output
// at `initial_high`, with libgpiod. Throws std::runtime_error at start-up when the chip or line
// cannot be opened, naming both, the config fields and what to check.
std::unique_ptr<GpioLineInterface> OpenGpiodOutputLine(const std::string& chip_path, unsigned line,
                                                       bool initial_high);

}  // namespace handpick::hardware
