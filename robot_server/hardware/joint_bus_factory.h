// Builds the joint bus backend that the configuration names (servo_bus.backend).
#pragma once

#include <memory>

#include "handpick/config/arm.pb.h"
#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::hardware {

// The backend for `bus.backend()`: "sim" (SimJointBus on the steady clock, or manual when
// servo_bus.sim.clock is "manual"; the seed's link lengths, Table 1) or "dynamixel"
// (DynamixelJointBus on the serial device servo_bus.device).
// Throws std::invalid_argument at start-up for an unknown backend (naming servo_bus.backend
// and the accepted values) or an unusable configuration.
std::unique_ptr<JointBusInterface> MakeJointBus(const config::ServoBusConfig& bus);

// As above, with the sim's gravity model taking its link lengths from `arm` (a_m of the
// shoulder, elbow and wrist_pitch links).
std::unique_ptr<JointBusInterface> MakeJointBus(const config::ServoBusConfig& bus,
                                                const config::ArmConfig& arm);

}  // namespace handpick::hardware
