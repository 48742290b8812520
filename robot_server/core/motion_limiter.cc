#include "robot_server/core/motion_limiter.h"

#include <algorithm>
#include <cmath>

namespace handpick::robot {
namespace {

using kinematics::DegToRad;

JointLimit LimitFromConfig(const config::JointMotionLimits& joint) {
  return {DegToRad(joint.max_speed_deg_s()), DegToRad(joint.max_accel_deg_s2())};
}

}  // namespace

MotionLimiter::MotionLimiter(const std::array<JointLimit, 4>& limits) : limits_(limits) {}

MotionLimiter MotionLimiter::FromConfig(const config::MotionConfig& config) {
  return MotionLimiter({LimitFromConfig(config.waist()), LimitFromConfig(config.shoulder()),
                        LimitFromConfig(config.elbow()), LimitFromConfig(config.wrist_pitch())});
}

JointVector MotionLimiter::max_speeds() const {
  JointVector speeds;
  for (int j = 0; j < 4; ++j) speeds[j] = limits_[j].max_speed_rad_s;
  return speeds;
}

void MotionLimiter::Reset(const JointVector& position) {
  position_ = position;
  velocity_.setZero();
}

const JointVector& MotionLimiter::Step(const JointVector& goal, double dt_s, double speed_scale) {
  if (!goal.allFinite() || !std::isfinite(dt_s) || dt_s <= 0 || !std::isfinite(speed_scale)) {
    return position_;
  }
  const double scale = std::clamp(speed_scale, 0.0, 1.0);
  for (int j = 0; j < 4; ++j) position_[j] = StepJoint(j, goal[j], dt_s, scale);
  return position_;
}

// Speed toward the goal is the smallest of the scaled limit and the fastest speed from which
// the joint can still brake to rest at the goal in whole control steps (the discrete braking
// curve, so the last step is within the acceleration limit); acceleration bounds the change.
double MotionLimiter::StepJoint(int j, double goal, double dt_s, double scale) {
  const JointLimit& limit = limits_[j];
  const double error = goal - position_[j];
  const double max_change = limit.max_accel_rad_s2 * dt_s;
  const double braking_speed =
      max_change * (std::sqrt(0.25 + 2.0 * std::abs(error) / (max_change * dt_s)) - 0.5);
  const double wanted =
      std::copysign(std::min(limit.max_speed_rad_s * scale, braking_speed), error);
  double v = std::clamp(wanted, velocity_[j] - max_change, velocity_[j] + max_change);
  double next = position_[j] + v * dt_s;
  // Reaching the goal this step at a speed that one step of braking can absorb: land on it;
  // the next step brakes the remaining speed to zero.
  if ((goal - next) * error <= 0 && std::abs(v) <= max_change * (1 + 1e-9)) next = goal;
  // A step longer than the ones before (a late cycle) could carry the joint past its goal, and
  // so could the speed left after landing on it: stop on the goal instead, so a joint never
  // overshoots where it was sent.
  if (error == 0 || (goal - next) * error < 0) {
    next = goal;
    v = 0;
  }
  velocity_[j] = v;
  return next;
}

const JointVector& MotionLimiter::Brake(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0) return position_;
  for (int j = 0; j < 4; ++j) {
    const double max_change = limits_[j].max_accel_rad_s2 * dt_s;
    const double v = velocity_[j];
    velocity_[j] = std::abs(v) <= max_change ? 0.0 : v - std::copysign(max_change, v);
    position_[j] += velocity_[j] * dt_s;
  }
  return position_;
}

bool MotionLimiter::Arrived(const JointVector& goal, double tolerance_rad) const {
  return ((goal - position_).cwiseAbs().array() <= tolerance_rad).all() &&
         (velocity_.cwiseAbs().array() <= 1e-3).all();
}

}  // namespace handpick::robot
