// handpick-dxl calibrate: with torque off, the person sets the arm in the zero pose and in the
// check pose; the tool derives each joint's zero offset, direction and limits, checks the
// result with forward kinematics and writes a configuration file robot_server --config loads.
#pragma once

#include <CLI/CLI.hpp>

#include "handpick/config/robot.pb.h"
#include "robot_server/tools/dxl/dxl_bus.h"
#include "robot_server/tools/dxl/guided_options.h"
#include "robot_server/tools/dxl/prompt.h"

namespace handpick::dxl_tool {

void AddCalibrateCommand(CLI::App& app, GuidedOptions& guided);

int Calibrate(const Options& options, const GuidedOptions& guided,
              const config::RobotConfig& config, Prompter& prompter);

}  // namespace handpick::dxl_tool
