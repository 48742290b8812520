// Turns joint goals into a setpoint stream that respects each joint's speed and acceleration
// limits and the operator's speed setting, stopping at the goal without overshoot.
#pragma once

#include <array>

#include "handpick/config/robot.pb.h"
#include "shared/kinematics/joint_vector.h"

namespace handpick::robot {

using kinematics::JointVector;

struct JointLimit {
  double max_speed_rad_s = 1;
  double max_accel_rad_s2 = 1;
};

class MotionLimiter {
 public:
  explicit MotionLimiter(const std::array<JointLimit, 4>& limits);
  // Limits from the robot configuration (degrees there, radians here).
  static MotionLimiter FromConfig(const config::MotionConfig& config);

  // Starts from a measured position at rest: no jump, whatever came before.
  void Reset(const JointVector& position);
  // Advances the setpoint by `dt_s` toward `goal`, speeds scaled by `speed_scale` (0–1].
  // Non-finite goals or time steps leave the setpoint where it is.
  const JointVector& Step(const JointVector& goal, double dt_s, double speed_scale);
  // Brakes every joint at its acceleration limit (for hold and e-stop ramps).
  const JointVector& Brake(double dt_s);

  const JointVector& position() const { return position_; }
  const JointVector& velocity() const { return velocity_; }
  // Each joint's speed limit (rad/s), before the operator's speed setting.
  JointVector max_speeds() const;
  // True when every joint is within `tolerance_rad` of `goal` and nearly at rest.
  bool Arrived(const JointVector& goal, double tolerance_rad) const;

 private:
  double StepJoint(int joint, double goal, double dt_s, double speed_scale);

  std::array<JointLimit, 4> limits_;
  JointVector position_ = JointVector::Zero();
  JointVector velocity_ = JointVector::Zero();
};

}  // namespace handpick::robot
