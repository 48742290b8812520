#include "robot_server/hardware/hardware_config_validation.h"

#include <algorithm>
#include <cstdio>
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

std::string Degrees(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// The active self-check's steps against its tolerances and the joints' speed limits.
void CheckSelfCheck(const config::RobotConfig& config, std::vector<config::ConfigIssue>* issues) {
  const config::SelfCheckConfig& check = config.self_check();
  if (check.follow_tolerance_deg() >= check.step_deg() / 2) {
    issues->push_back({"", 0, 0, "self_check.follow_tolerance_deg",
                       "must be below half of self_check.step_deg (" + Degrees(check.step_deg()) +
                           " deg), or a joint that did not move could pass; lower it or take "
                           "a larger step"});
  }
  const config::MotionConfig& motion = config.motion();
  double slowest = motion.waist().max_speed_deg_s();
  for (const auto* joint : {&motion.shoulder(), &motion.elbow(), &motion.wrist_pitch()}) {
    slowest = std::min(slowest, joint->max_speed_deg_s());
  }
  if (check.speed_deg_s() > slowest) {
    issues->push_back({"", 0, 0, "self_check.speed_deg_s",
                       "above the slowest joint's motion max_speed_deg_s (" + Degrees(slowest) +
                           " deg/s); the check would run faster than configured"});
  }
}

}  // namespace

std::vector<config::ConfigIssue> CheckRobotHardwareConfig(const config::RobotConfig& config) {
  const config::ServoBusConfig& bus = config.servo_bus();
  std::vector<config::ConfigIssue> issues;
  CheckBackend(bus, &issues);
  AppendNew(dynamixel::CheckServoBusConfig(bus), &issues);
  if (bus.backend() == "sim") AppendNew(ValidateSimJointBusConfig(bus), &issues);
  AppendNew(ValidateToolDriversConfig(config.tools()), &issues);
  CheckSelfCheck(config, &issues);
  return issues;
}

config::RobotConfig LoadCheckedRobotConfig(const std::optional<std::filesystem::path>& path) {
  return config::LoadRobotConfig(path, CheckRobotHardwareConfig);
}

}  // namespace handpick::hardware
