// Datasheet figures of the Dynamixel models the arm uses, as far as the simulation needs them.
#pragma once

#include <optional>
#include <string_view>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/joint_bus_interface.h"
#include "robot_server/hardware/joint_servo_config.h"

namespace handpick::hardware {

// One servo model's travel, speed, torque and mass (ROBOTIS e-Manual, at 12 V).
struct ServoModelSpec {
  std::string_view name;
  int max_tick = 0;            // highest raw position; the lowest is 0
  double rad_per_tick = 0;     // position resolution
  double max_speed_rad_s = 0;  // no-load speed
  double stall_torque_nm = 0;  // load 1.0 in feedback
  double stall_current_a = 0;  // supply current at load 1.0
  double mass_kg = 0;
};

// The spec of `model` ("mx28-p1", "mx28-p2", "ax12a"), or nullopt when unknown.
std::optional<ServoModelSpec> FindServoModel(std::string_view model);

// The accepted model names, for error messages: "mx28-p1, mx28-p2, ax12a".
std::string_view KnownServoModels();

// Joint-angle travel of one servo: its raw range (narrowed by min/max_position_ticks when set)
// mapped through zero offset and direction.
struct JointTravel {
  double min_rad = 0;
  double max_rad = 0;
};
JointTravel TravelOf(const ServoModelSpec& spec, const config::JointServoConfig& joint);


}  // namespace handpick::hardware
