// Semantic checks of the servo bus configuration that the simulated backend relies on and
// that the schema's bounds cannot express.
#pragma once

#include <vector>

#include "handpick/config/servo.pb.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware {

// Issues with `bus` for the sim backend, fields named from "servo_bus.": the schema's bounds on
// servo_bus.sim (so a config built in code is checked too), known servo models,
// direction ±1, zero offsets inside the model's ticks, clock mode, overheat above ambient,
// servo undervoltage limit below the supply. Empty when usable.
std::vector<config::ConfigIssue> ValidateSimJointBusConfig(const config::ServoBusConfig& bus);

}  // namespace handpick::hardware
