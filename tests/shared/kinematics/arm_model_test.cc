// Forward kinematics of the D-H model against the seed's Eq. (1), and joint-limit checks.
#include "shared/kinematics/arm_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/shared/kinematics/reachable_targets.h"

namespace handpick::kinematics {
namespace {

class ArmModelTest : public ::testing::Test {
 protected:
  ArmModel arm_ = testing::DefaultArm();
};

// Eq. (1) written out with the seed's link names (a1 = 200, a2 = 179, a3 = 140 mm, d1 = 53).
Eigen::Matrix4d SeedEquationOne(const JointVector& q) {
  constexpr double d1 = 0.053, a1 = 0.200, a2 = 0.179, a3 = 0.140;
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double t2 = q[1], t23 = q[1] + q[2], t234 = q[1] + q[2] + q[3];
  const double reach = a3 * std::cos(t234) + a2 * std::cos(t23) + a1 * std::cos(t2);
  Eigen::Matrix4d t;
  t << std::cos(t234) * c1, -std::sin(t234) * c1, s1, c1 * reach,  //
      std::cos(t234) * s1, -std::sin(t234) * s1, -c1, s1 * reach,  //
      std::sin(t234), std::cos(t234), 0,
      a3 * std::sin(t234) + a2 * std::sin(t23) + a1 * std::sin(t2) + d1,  //
      0, 0, 0, 1;
  return t;
}

TEST_F(ArmModelTest, ZeroJointsStretchTheArmAlongX) {
  const ArmPose pose = arm_.ForwardPose(JointVector::Zero());
  EXPECT_NEAR(pose.position_m.x(), 0.200 + 0.179 + 0.140, 1e-15);
  EXPECT_NEAR(pose.position_m.y(), 0, 1e-15);
  EXPECT_NEAR(pose.position_m.z(), 0.053, 1e-15);
  EXPECT_EQ(pose.approach_pitch_rad, 0);
}

TEST_F(ArmModelTest, FullFrameMatchesSeedEquationOneForRandomJoints) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q(angle(random), angle(random), angle(random), angle(random));
    const Eigen::Matrix4d ours = arm_.ForwardFrame(q).matrix();
    ASSERT_TRUE(ours.isApprox(SeedEquationOne(q), 1e-12)) << "q = " << q.transpose() << "\n"
                                                          << ours << "\nvs\n"
                                                          << SeedEquationOne(q);
  }
}

TEST_F(ArmModelTest, PlanarPositionEqualsTheDhProductForEveryFrame) {
  std::mt19937 random(8);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q(angle(random), angle(random), angle(random), angle(random));
    for (int frames = 0; frames <= kJointCount; ++frames) {
      ASSERT_LE(
          (arm_.ForwardPosition(q, frames) - arm_.ForwardFrame(q, frames).translation()).norm(),
          1e-15)
          << "frames " << frames << " q = " << q.transpose();
    }
  }
}

TEST_F(ArmModelTest, WristCentreIsOneWristLinkBehindTheGripperPoint) {
  const JointVector q(0.3, 1.1, -0.7, 0.2);
  const Eigen::Isometry3d tip = arm_.ForwardFrame(q);
  const Eigen::Vector3d wrist = arm_.ForwardPosition(q, 3);
  const Eigen::Vector3d expected = tip.translation() - 0.140 * tip.linear().col(0);
  EXPECT_TRUE(wrist.isApprox(expected, 1e-12)) << wrist.transpose();
}

TEST_F(ArmModelTest, PitchIsTheSumOfTheLastThreeJointsWrapped) {
  EXPECT_NEAR(arm_.ForwardPose(JointVector(0, 0.5, -0.2, 0.1)).approach_pitch_rad, 0.4, 1e-15);
  EXPECT_NEAR(arm_.ForwardPose(JointVector(0, 3.0, 0.0, 1.0)).approach_pitch_rad, 4.0 - 2 * M_PI,
              1e-15);
}

TEST_F(ArmModelTest, JointLimitsNameTheFirstOffendingJoint) {
  int violated = -1;
  EXPECT_TRUE(arm_.WithinJointLimits(JointVector(0, 0, 0, 0), &violated));
  EXPECT_TRUE(arm_.WithinJointLimits(JointVector(M_PI, M_PI, DegToRad(-150), 0), &violated));
  EXPECT_FALSE(arm_.WithinJointLimits(JointVector(0, -0.01, 0, 0), &violated));
  EXPECT_EQ(violated, kShoulder);
  EXPECT_FALSE(arm_.WithinJointLimits(JointVector(0, 1, 0.01, 0), &violated));
  EXPECT_EQ(violated, kElbow);
  EXPECT_FALSE(arm_.WithinJointLimits(JointVector(0, 1, -1, DegToRad(151)), &violated));
  EXPECT_EQ(violated, kWristPitch);
}

TEST(WrapNearestTest, PicksTheRepresentativeInsideTheLimitsNearestTheReference) {
  // A waist with ±270° of travel standing at -170°: 170° is reached as -190° (20° away)
  // rather than as 170° (340° away).
  EXPECT_NEAR(WrapNearest(DegToRad(170), DegToRad(-170), DegToRad(-270), DegToRad(270)),
              DegToRad(-190), 1e-12);
  // With ±180° of travel only 170° itself fits, whatever the reference.
  EXPECT_NEAR(WrapNearest(DegToRad(170), DegToRad(-170), -M_PI, M_PI), DegToRad(170), 1e-12);
  // Nothing fits: the representative nearest the reference is returned for the limit check.
  EXPECT_NEAR(WrapNearest(DegToRad(-10), 0, 0, M_PI), DegToRad(-10), 1e-12);
}

}  // namespace
}  // namespace handpick::kinematics
