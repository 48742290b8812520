// The link transforms composed along the chain equal the kinematics' forward frames.
#include "shared/telemetry/link_transforms.h"

#include <gtest/gtest.h>

#include <random>

#include "shared/config/config_loader.h"

namespace handpick::telemetry {
namespace {

kinematics::ArmModel DefaultArm() {
  return kinematics::ArmModel::FromConfig(config::LoadRobotConfig(std::nullopt).arm());
}

Eigen::Isometry3d AsIsometry(const foxglove::FrameTransform& transform) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(transform.translation().x(), transform.translation().y(),
                                      transform.translation().z());
  out.linear() = Eigen::Quaterniond(transform.rotation().w(), transform.rotation().x(),
                                    transform.rotation().y(), transform.rotation().z())
                     .toRotationMatrix();
  return out;
}

TEST(LinkTransforms, ChainFromBaseToGripperMatchesForwardKinematics) {
  const kinematics::ArmModel arm = DefaultArm();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    const kinematics::JointVector joints(angle(random), angle(random), angle(random),
                                         angle(random));
    const foxglove::FrameTransforms transforms = LinkTransforms(arm, joints, 5, "arm1/");
    ASSERT_EQ(transforms.transforms_size(), kLinkTransformCount);
    Eigen::Isometry3d chain = Eigen::Isometry3d::Identity();
    for (int link = 1; link <= kLinkTransformCount; ++link) {
      const auto& transform = transforms.transforms(link - 1);
      EXPECT_EQ(transform.parent_frame_id(), "arm1/" + std::string(LinkFrameName(link - 1)));
      EXPECT_EQ(transform.child_frame_id(), "arm1/" + std::string(LinkFrameName(link)));
      chain = chain * AsIsometry(transform);
      const int frame = std::min(link, kinematics::kJointCount);
      EXPECT_TRUE(chain.isApprox(arm.ForwardFrame(joints, frame), 1e-9)) << "link " << link;
    }
    EXPECT_TRUE(chain.translation().isApprox(arm.ForwardPose(joints).position_m, 1e-9));
  }
}

TEST(LinkTransforms, TimestampAndFrameNamesFollowTheArguments) {
  const foxglove::FrameTransforms transforms =
      LinkTransforms(DefaultArm(), kinematics::JointVector::Zero(), 1'700'000'000'123'456'789);
  EXPECT_EQ(transforms.transforms(0).timestamp().seconds(), 1'700'000'000);
  EXPECT_EQ(transforms.transforms(0).timestamp().nanos(), 123'456'789);
  EXPECT_EQ(transforms.transforms(0).parent_frame_id(), "base");
  EXPECT_EQ(transforms.transforms(kLinkTransformCount - 1).child_frame_id(), "gripper");
}

TEST(LinkTransforms, JointAnglesComeFromTheArmServoPositions) {
  handpick_JointState state{};
  for (int i = 0; i < 4; ++i) state.joints[i].position_rad = 0.1 * (i + 1);
  state.tools[0].position_rad = 9;
  EXPECT_TRUE(JointAnglesOf(state).isApprox(kinematics::JointVector(0.1, 0.2, 0.3, 0.4)));
}

}  // namespace
}  // namespace handpick::telemetry
