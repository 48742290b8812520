#include "robot_server/hardware/sim/sim_bus_config_validation.h"

#include <string>

#include "robot_server/hardware/joint_bus_interface.h"
#include "robot_server/hardware/sim/servo_model.h"

namespace handpick::hardware {
namespace {

constexpr char kWhere[] = "<robot config>";

void CheckJoint(const config::ServoBusConfig& bus, Joint joint,
                std::vector<config::ConfigIssue>* issues) {
  const std::string prefix = "servo_bus." + std::string(JointName(joint)) + ".";
  const auto& servo = JointServoConfigOf(bus, joint);
  const auto spec = FindServoModel(servo.model());
  if (!spec) {
    issues->push_back({kWhere, 0, 0, prefix + "model",
                       "unknown servo model \"" + servo.model() + "\"; use one of " +
                           std::string(KnownServoModels())});
    return;
  }
  if (servo.direction() != 1 && servo.direction() != -1) {
    issues->push_back({kWhere, 0, 0, prefix + "direction",
                       "is " + std::to_string(servo.direction()) + "; use 1 or -1"});
  }
  if (servo.zero_offset_ticks() < 0 || servo.zero_offset_ticks() > spec->max_tick) {
    issues->push_back({kWhere, 0, 0, prefix + "zero_offset_ticks",
                       "is " + std::to_string(servo.zero_offset_ticks()) + "; a " +
                           std::string(spec->name) + " accepts 0 … " +
                           std::to_string(spec->max_tick)});
  }
}

void CheckModel(const config::SimBusConfig& sim, std::vector<config::ConfigIssue>* issues) {
  if (sim.clock() != "steady" && sim.clock() != "manual") {
    issues->push_back({kWhere, 0, 0, "servo_bus.sim.clock",
                       "unknown clock mode \"" + sim.clock() + "\"; use \"steady\" or \"manual\""});
  }
  if (sim.overheat_c() <= sim.ambient_c()) {
    issues->push_back({kWhere, 0, 0, "servo_bus.sim.overheat_c",
                       "is " + std::to_string(sim.overheat_c()) +
                           " °C, not above ambient_c; raise it above " +
                           std::to_string(sim.ambient_c()) + " °C"});
  }
  if (sim.min_voltage_v() >= sim.supply_voltage_v()) {
    issues->push_back({kWhere, 0, 0, "servo_bus.sim.min_voltage_v",
                       "is " + std::to_string(sim.min_voltage_v()) +
                           " V, not below supply_voltage_v; every read would report an "
                           "input-voltage error"});
  }
}

}  // namespace

std::vector<config::ConfigIssue> ValidateSimJointBusConfig(const config::ServoBusConfig& bus) {
  std::vector<config::ConfigIssue> issues = config::Validate(bus.sim(), kWhere, nullptr);
  for (auto& issue : issues) issue.field = "servo_bus.sim." + issue.field;
  for (std::size_t i = 0; i < kJointCount; ++i) CheckJoint(bus, static_cast<Joint>(i), &issues);
  CheckModel(bus.sim(), &issues);
  return issues;
}

}  // namespace handpick::hardware
