#include "robot_server/hardware/joint_bus_factory.h"

#include <stdexcept>
#include <string>

#include "robot_server/hardware/dynamixel/dynamixel_joint_bus.h"
#include "robot_server/hardware/sim/sim_joint_bus.h"

namespace handpick::hardware {
namespace {

constexpr char kAcceptedBackends[] = "\"sim\", \"dynamixel\"";

std::unique_ptr<JointBusInterface> MakeForGeometry(const config::ServoBusConfig& bus,
                                                   const ArmGeometry& geometry) {
  if (bus.backend() == "sim") {
    SimJointBus::Clock clock;
    if (bus.sim().clock() == "steady") clock = SteadyClockSeconds;
    return std::make_unique<SimJointBus>(bus, geometry, std::move(clock));
  }
  if (bus.backend() == "dynamixel") return dynamixel::DynamixelJointBus::Create(bus);
  throw std::invalid_argument("servo_bus.backend: unknown joint bus backend \"" + bus.backend() +
                              "\"; accepted values: " + kAcceptedBackends);
}

}  // namespace

std::unique_ptr<JointBusInterface> MakeJointBus(const config::ServoBusConfig& bus) {
  return MakeForGeometry(bus, ArmGeometry{});
}

std::unique_ptr<JointBusInterface> MakeJointBus(const config::ServoBusConfig& bus,
                                                const config::ArmConfig& arm) {
  return MakeForGeometry(bus, GeometryOf(arm));
}

}  // namespace handpick::hardware
