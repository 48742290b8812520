// Measures of an arm's motion from a run of JointState samples, for asserting "held still",
// "stopped" and "moved smoothly" in system tests. Pure functions.
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "handpick_robot.h"

namespace handpick::system_testing {

inline constexpr int kJoints = 4;
using JointSpeeds = std::array<double, kJoints>;  // rad/s, per arm joint

// Each joint's max_speed_deg_s of the robot configuration `robot_config` (merged over the
// defaults, like robot_server does) times its default_speed_scale, in rad/s.
JointSpeeds ConfiguredJointSpeeds(const std::filesystem::path& robot_config);

// Largest distance (rad) of any joint's measured position from its first sample's position.
double MaxDrift(const std::vector<handpick_JointState>& states);
// Largest |velocity_rad_s| of any joint in any sample.
double MaxAbsVelocity(const std::vector<handpick_JointState>& states);

// The worst step between consecutive samples beyond what `max_speed_rad_s` allows in the
// time between them plus `margin_rad`, over measured positions and goals; <= 0 when every
// step is within the bound. `worst_joint` and `worst_step_rad` describe the worst one.
struct StepCheck {
  double excess_rad = 0;
  int worst_joint = -1;
  double worst_step_rad = 0;
  double allowed_rad = 0;
};
StepCheck CheckSteps(const std::vector<handpick_JointState>& states,
                     const JointSpeeds& max_speed_rad_s, double margin_rad);

}  // namespace handpick::system_testing
