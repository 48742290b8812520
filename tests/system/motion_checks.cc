#include "tests/system/motion_checks.h"

#include <algorithm>
#include <cmath>

#include "shared/config/config_loader.h"

namespace handpick::system_testing {

JointSpeeds ConfiguredJointSpeeds(const std::filesystem::path& robot_config) {
  const config::RobotConfig config = config::LoadRobotConfig(robot_config);
  const config::MotionConfig& motion = config.motion();
  const double scale = motion.default_speed_scale() * 3.14159265358979323846 / 180.0;
  return {motion.waist().max_speed_deg_s() * scale, motion.shoulder().max_speed_deg_s() * scale,
          motion.elbow().max_speed_deg_s() * scale, motion.wrist_pitch().max_speed_deg_s() * scale};
}

double MaxDrift(const std::vector<handpick_JointState>& states) {
  double drift = 0;
  for (const handpick_JointState& state : states) {
    for (int j = 0; j < kJoints; ++j) {
      drift = std::max(
          drift, std::abs(state.joints[j].position_rad - states.front().joints[j].position_rad));
    }
  }
  return drift;
}

double MaxAbsVelocity(const std::vector<handpick_JointState>& states) {
  double fastest = 0;
  for (const handpick_JointState& state : states) {
    for (int j = 0; j < kJoints; ++j) {
      fastest = std::max(fastest, std::abs(state.joints[j].velocity_rad_s));
    }
  }
  return fastest;
}

StepCheck CheckSteps(const std::vector<handpick_JointState>& states,
                     const JointSpeeds& max_speed_rad_s, double margin_rad) {
  StepCheck worst{-1e9, -1, 0, 0};
  for (std::size_t i = 1; i < states.size(); ++i) {
    const double dt_s = static_cast<double>(states[i].time_us - states[i - 1].time_us) / 1e6;
    for (int j = 0; j < kJoints; ++j) {
      const double allowed = max_speed_rad_s[j] * std::max(dt_s, 0.0) + margin_rad;
      const double moved =
          std::abs(states[i].joints[j].position_rad - states[i - 1].joints[j].position_rad);
      const double goal_moved =
          std::abs(states[i].joints[j].goal_rad - states[i - 1].joints[j].goal_rad);
      const double step = std::max(moved, goal_moved);
      if (step - allowed > worst.excess_rad) worst = {step - allowed, j, step, allowed};
    }
  }
  return worst;
}

}  // namespace handpick::system_testing
