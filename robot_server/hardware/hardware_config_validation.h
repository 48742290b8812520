// The hardware rules of a robot configuration that the schema's bounds cannot express, checked
// when the file is loaded so --print-config and start-up refuse it with file:line:field.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "handpick/config/robot.pb.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware {

// Every issue of the servo bus and tool drivers of `config`: unknown backend, unknown servo
// model, an id used twice, direction, zero offset or limits outside the model's ticks, a baud
// rate the servos cannot use, the simulated bus's and tool drivers' own rules, and the
// self-check's tolerance against its step and its speed against the joints'. Fields are
// named by dotted path; file and line are left to the loader.
std::vector<config::ConfigIssue> CheckRobotHardwareConfig(const config::RobotConfig& config);

// config::LoadRobotConfig with CheckRobotHardwareConfig: how robot_server and handpick-dxl load.
config::RobotConfig LoadCheckedRobotConfig(const std::optional<std::filesystem::path>& path);

}  // namespace handpick::hardware
