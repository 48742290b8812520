// Every check of the tool drivers' configuration, the schema's bounds included, so a config
// built in code is held to the same rules as a loaded file.
#pragma once

#include <string>
#include <vector>

#include "handpick/config/servo.pb.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware {

// Issues with `tools`, fields named from "tools.": schema bounds, backend name, pulse range
// inside the period and not empty, angle limits inside the servo's range, initial angles inside
// the limits, distinct PWM channels and non-empty paths for the linux backend.
std::vector<config::ConfigIssue> ValidateToolDriversConfig(const config::ToolDriversConfig& tools);

// One text listing `issues` under `what`, for start-up exceptions.
std::string DescribeIssues(std::string_view what, const std::vector<config::ConfigIssue>& issues);

}  // namespace handpick::hardware
