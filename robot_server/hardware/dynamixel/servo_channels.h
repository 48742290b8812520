// The four joints' servos as the bus driver uses them, built from config::ServoBusConfig
// after the semantic checks that the schema's bounds cannot express.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/dynamixel/control_table.h"
#include "robot_server/hardware/joint_bus_interface.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware::dynamixel {

struct ServoChannel {
  Joint joint = Joint::kWaist;
  std::uint8_t id = 0;
  const ServoModel* model = nullptr;
  std::int32_t zero_offset_ticks = 0;
  int direction = 1;
  std::int32_t min_ticks = 0;  // angle limits written to the servo and enforced on goals
  std::int32_t max_ticks = 0;

  // Joint angle (rad) of raw position `ticks`.
  double TicksToJoint(std::int32_t ticks) const;
  // Raw position of joint angle `rad` (not clamped).
  double JointToTicks(double rad) const;
};

using ServoChannels = std::array<ServoChannel, kJointCount>;

// Every problem of `bus` that the schema cannot catch: unknown model, duplicate or broadcast
// id, direction 0, zero offset or limits outside the model's range, unusable baud rate.
std::vector<config::ConfigIssue> CheckServoBusConfig(const config::ServoBusConfig& bus);

// The channels of `bus`; throws config::ConfigError when CheckServoBusConfig finds issues.
ServoChannels ChannelsFromConfig(const config::ServoBusConfig& bus);

}  // namespace handpick::hardware::dynamixel
