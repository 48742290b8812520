// handpick-dxl setup: gives each joint's servo its configured id and the bus rate, one servo at
// a time ("connect only the next servo, press Enter"), checks the whole chain, and prints the
// servo_bus configuration snippet.
#pragma once

#include <CLI/CLI.hpp>

#include "handpick/config/robot.pb.h"
#include "robot_server/tools/dxl/dxl_bus.h"
#include "robot_server/tools/dxl/guided_options.h"
#include "robot_server/tools/dxl/prompt.h"

namespace handpick::dxl_tool {

void AddSetupCommand(CLI::App& app, GuidedOptions& guided);

int Setup(const Options& options, const GuidedOptions& guided, const config::RobotConfig& config,
          Prompter& prompter);

}  // namespace handpick::dxl_tool
