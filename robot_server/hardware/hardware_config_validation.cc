#include "robot_server/hardware/hardware_config_validation.h"

#include <algorithm>
#include <string>

#include "robot_server/hardware/dynamixel/servo_channels.h"
#include "robot_server/hardware/sim/sim_bus_config_validation.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_config_validation.h"

namespace handpick::hardware {
namespace {

// Appends the issues of `more` whose field `issues` does not name yet: the sim and dynamixel
// checks share the per-joint rules, and one mistake should be reported once.
void AppendNew(std::vector<config::ConfigIssue> more, std::vector<config::ConfigIssue>* issues) {
  for (config::ConfigIssue& issue : more) {
    const bool known = std::any_of(issues->begin(), issues->end(),
                                   [&](const auto& seen) { return seen.field == issue.field; });
    if (!known) issues->push_back(std::move(issue));
  }
}

void CheckBackend(const config::ServoBusConfig& bus, std::vector<config::ConfigIssue>* issues) {
  if (bus.backend() == "sim" || bus.backend() == "dynamixel") return;
  issues->push_back({"", 0, 0, "servo_bus.backend",
                     "unknown joint bus backend \"" + bus.backend() +
                         "\"; use \"sim\" (simulated arm) or \"dynamixel\" (serial bus)"});
}

}  // namespace

std::vector<config::ConfigIssue> CheckRobotHardwareConfig(const config::RobotConfig& config) {
  const config::ServoBusConfig& bus = config.servo_bus();
  std::vector<config::ConfigIssue> issues;
  CheckBackend(bus, &issues);
  AppendNew(dynamixel::CheckServoBusConfig(bus), &issues);
  if (bus.backend() == "sim") AppendNew(ValidateSimJointBusConfig(bus), &issues);
  AppendNew(ValidateToolDriversConfig(config.tools()), &issues);
  return issues;
}

config::RobotConfig LoadCheckedRobotConfig(const std::optional<std::filesystem::path>& path) {
  return config::LoadRobotConfig(path, CheckRobotHardwareConfig);
}

}  // namespace handpick::hardware
