// Shared set-up for the simulated bus tests: the built-in robot configuration, manual time.
#pragma once

#include "robot_server/hardware/sim/sim_joint_bus.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware::testing {

// The built-in defaults' servo bus (the seed's arm), unchanged.
inline config::ServoBusConfig DefaultBusConfig() {
  return config::LoadRobotConfig(std::nullopt).servo_bus();
}

// Goals that hold every joint at `positions` at the servos' maximum speed.
inline JointGoals GoalsAt(const std::array<double, kJointCount>& positions) {
  JointGoals goals{};
  for (std::size_t i = 0; i < kJointCount; ++i) goals[i].position_rad = positions[i];
  return goals;
}

// Brings `bus` to kTorqueOn; returns false when a step failed.
inline bool PowerUp(SimJointBus& bus) {
  return bus.Configure() == BusStatus::kOk && bus.SetTorque(true) == BusStatus::kOk;
}

}  // namespace handpick::hardware::testing
