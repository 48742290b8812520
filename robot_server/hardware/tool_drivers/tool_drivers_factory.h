// Builds the tool drivers that the configuration names (tools.backend).
#pragma once

#include <memory>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_interface.h"

namespace handpick::hardware {

// "sim" (SimToolOutputs) or "linux" (sysfs PWM under tools.sysfs_root + the cutter's GPIO line,
// requested at the inactive level now). Throws at start-up: std::invalid_argument listing every
// configuration issue (unknown backend included), std::runtime_error when the GPIO chip or line
// cannot be opened.
std::unique_ptr<ToolDriversInterface> MakeToolDrivers(const config::ToolDriversConfig& config);

}  // namespace handpick::hardware
