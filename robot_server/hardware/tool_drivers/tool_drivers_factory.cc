#include "robot_server/hardware/tool_drivers/tool_drivers_factory.h"

#include <stdexcept>

#include "robot_server/hardware/tool_drivers/linux_tool_outputs.h"
#include "robot_server/hardware/tool_drivers/sim_tool_outputs.h"
#include "robot_server/hardware/tool_drivers/tool_drivers.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_config_validation.h"

namespace handpick::hardware {
namespace {

// The real sysfs, shared by every linux backend (it holds no state).
SysfsIoInterface* RealSysfs() {
  static PosixSysfsIo io;
  return &io;
}

}  // namespace

std::unique_ptr<ToolDriversInterface> MakeToolDrivers(const config::ToolDriversConfig& config) {
  const auto issues = ValidateToolDriversConfig(config);
  if (!issues.empty()) {
    throw std::invalid_argument(DescribeIssues("cannot build the tool drivers:", issues));
  }
  if (config.backend() == "sim") {
    return std::make_unique<ToolDrivers>(config, std::make_unique<SimToolOutputs>(config), "sim");
  }
  auto line = OpenGpiodOutputLine(config.cutter_gpio_chip(), config.cutter_gpio_line(),
                                  /*initial_high=*/!config.cutter_active_high());
  return std::make_unique<ToolDrivers>(
      config, std::make_unique<LinuxToolOutputs>(config, RealSysfs(), std::move(line)), "linux");
}

}  // namespace handpick::hardware
