// The motion limiter keeps every joint inside its speed and acceleration limits and never
// overshoots a fixed goal.
#include "robot_server/core/motion_limiter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace handpick::robot {
namespace {

constexpr double kDt = 0.01;

class MotionLimiterTest : public ::testing::Test {
 protected:
  MotionLimiter limiter_{
      {JointLimit{1.0, 4.0}, JointLimit{1.0, 4.0}, JointLimit{2.0, 8.0}, JointLimit{2.0, 8.0}}};
};

TEST_F(MotionLimiterTest, ReachesAFixedGoalWithinLimitsAndWithoutOvershoot) {
  limiter_.Reset(JointVector::Zero());
  const JointVector goal(1.0, -0.5, 2.0, 0.1);
  JointVector previous_velocity = JointVector::Zero();
  for (int i = 0; i < 500; ++i) {
    const JointVector before = limiter_.position();
    limiter_.Step(goal, kDt, 1.0);
    const JointVector speed = (limiter_.position() - before) / kDt;
    EXPECT_LE(std::abs(speed[0]), 1.0 + 1e-9);
    EXPECT_LE(std::abs(speed[2]), 2.0 + 1e-9);
    EXPECT_LE(std::abs(limiter_.velocity()[0] - previous_velocity[0]), 4.0 * kDt + 1e-9);
    EXPECT_LE(std::abs(limiter_.velocity()[2] - previous_velocity[2]), 8.0 * kDt + 1e-9);
    for (int j = 0; j < 4; ++j) {
      EXPECT_LE(limiter_.position()[j] * std::copysign(1.0, goal[j]), std::abs(goal[j]) + 1e-12)
          << "joint " << j << " overshot at step " << i;
    }
    previous_velocity = limiter_.velocity();
  }
  EXPECT_TRUE(limiter_.Arrived(goal, 1e-9));
}

TEST_F(MotionLimiterTest, SpeedScaleSlowsTheMotion) {
  limiter_.Reset(JointVector::Zero());
  const JointVector goal(1.0, 0, 0, 0);
  for (int i = 0; i < 100; ++i) limiter_.Step(goal, kDt, 0.25);
  EXPECT_NEAR(limiter_.velocity()[0], 0.25, 1e-9);
}

TEST_F(MotionLimiterTest, ResetStartsAtTheMeasuredPositionWithoutAJump) {
  limiter_.Reset(JointVector(0.3, 0.2, -0.4, 0));
  limiter_.Step(JointVector(3, 3, -3, 3), kDt, 1.0);
  EXPECT_LE((limiter_.position() - JointVector(0.3, 0.2, -0.4, 0)).cwiseAbs().maxCoeff(),
            8.0 * kDt * kDt + 1e-12);
}

TEST_F(MotionLimiterTest, NonFiniteGoalOrTimeStepKeepsTheSetpoint) {
  limiter_.Reset(JointVector(0.1, 0.2, 0.3, 0.4));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  limiter_.Step(JointVector(nan, 0, 0, 0), kDt, 1.0);
  EXPECT_EQ(limiter_.position(), JointVector(0.1, 0.2, 0.3, 0.4));
  limiter_.Step(JointVector::Zero(), std::numeric_limits<double>::infinity(), 1.0);
  limiter_.Step(JointVector::Zero(), -kDt, 1.0);
  EXPECT_EQ(limiter_.position(), JointVector(0.1, 0.2, 0.3, 0.4));
}

TEST_F(MotionLimiterTest, GoalReversalDeceleratesInsteadOfJumping) {
  limiter_.Reset(JointVector::Zero());
  for (int i = 0; i < 100; ++i) limiter_.Step(JointVector(5, 0, 0, 0), kDt, 1.0);
  ASSERT_NEAR(limiter_.velocity()[0], 1.0, 1e-9);
  const double v_before = limiter_.velocity()[0];
  limiter_.Step(JointVector(-5, 0, 0, 0), kDt, 1.0);
  EXPECT_NEAR(limiter_.velocity()[0], v_before - 4.0 * kDt, 1e-9);
}

TEST_F(MotionLimiterTest, BrakeStopsWithinTheAccelerationLimit) {
  limiter_.Reset(JointVector::Zero());
  for (int i = 0; i < 100; ++i) limiter_.Step(JointVector(5, 5, 5, 5), kDt, 1.0);
  int steps = 0;
  while (limiter_.velocity().cwiseAbs().maxCoeff() > 0 && steps < 1000) {
    limiter_.Brake(kDt);
    ++steps;
  }
  EXPECT_EQ(limiter_.velocity().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(steps, 25, 1);  // 1 rad/s at 4 rad/s² → 0.25 s; 2 rad/s at 8 rad/s² → 0.25 s
}

TEST(MotionLimiterConfig, LimitsComeFromTheConfigInDegrees) {
  config::MotionConfig config;
  for (auto* joint : {config.mutable_waist(), config.mutable_shoulder(), config.mutable_elbow(),
                      config.mutable_wrist_pitch()}) {
    joint->set_max_speed_deg_s(180);
    joint->set_max_accel_deg_s2(1800);
  }
  MotionLimiter limiter = MotionLimiter::FromConfig(config);
  limiter.Reset(JointVector::Zero());
  for (int i = 0; i < 200; ++i) limiter.Step(JointVector(10, 10, 10, 10), kDt, 1.0);
  EXPECT_NEAR(limiter.velocity()[0], M_PI, 1e-9);
}

}  // namespace
}  // namespace handpick::robot
