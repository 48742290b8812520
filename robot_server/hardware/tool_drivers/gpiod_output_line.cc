#include <gpiod.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "robot_server/hardware/tool_drivers/gpio_line_interface.h"

namespace handpick::hardware {
namespace {

constexpr char kConsumer[] = "handpick-cutter";

// A requested libgpiod v1 output line, released with its chip on destruction.
class GpiodOutputLine final : public GpioLineInterface {
 public:
  GpiodOutputLine(gpiod_chip* chip, gpiod_line* line, std::string where)
      : chip_(chip), line_(line), where_(std::move(where)) {}
  ~GpiodOutputLine() override {
    gpiod_line_release(line_);
    gpiod_chip_close(chip_);
  }
  GpiodOutputLine(const GpiodOutputLine&) = delete;
  GpiodOutputLine& operator=(const GpiodOutputLine&) = delete;

  bool SetValue(bool high) override {
    if (gpiod_line_set_value(line_, high ? 1 : 0) == 0) return true;
    error_ = "cannot set " + where_ + ": " + std::strerror(errno);
    return false;
  }
  std::string_view last_error() const override { return error_; }

 private:
  gpiod_chip* chip_;
  gpiod_line* line_;
  std::string where_;
  std::string error_;
};

}  // namespace

std::unique_ptr<GpioLineInterface> OpenGpiodOutputLine(const std::string& chip_path, unsigned line,
                                                       bool initial_high) {
  const std::string where = "GPIO line " + std::to_string(line) + " of " + chip_path;
  gpiod_chip* chip = gpiod_chip_open(chip_path.c_str());
  if (chip == nullptr) {
    throw std::runtime_error("cannot open GPIO chip " + chip_path +
                             " for the cutter: " + std::strerror(errno) +
                             "; check tools.cutter_gpio_chip against `ls /dev/gpiochip*`, that "
                             "the user may open it (group gpio), or use tools.backend \"sim\"");
  }
  gpiod_line* handle = gpiod_chip_get_line(chip, line);
  if (handle == nullptr ||
      gpiod_line_request_output(handle, kConsumer, initial_high ? 1 : 0) != 0) {
    const std::string reason = std::strerror(errno);
    gpiod_chip_close(chip);
    throw std::runtime_error("cannot request " + where + " as the cutter output: " + reason +
                             "; check tools.cutter_gpio_line (`gpioinfo` lists lines and users)");
  }
  return std::make_unique<GpiodOutputLine>(chip, handle, where);
}

}  // namespace handpick::hardware
