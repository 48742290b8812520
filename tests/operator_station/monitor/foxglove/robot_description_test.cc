// The URDF of the arm: frame names match the tf channel, and the fixed joints compose to the
// forward kinematics of the zero pose.
#include "operator_station/monitor/foxglove/robot_description.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <regex>

#include "shared/config/config_loader.h"
#include "shared/telemetry/link_transforms.h"

namespace handpick::foxglove_bridge {
namespace {

kinematics::ArmModel DefaultArm() {
  return kinematics::ArmModel::FromConfig(config::LoadRobotConfig({}).arm());
}

// Composes every <joint> origin of the URDF in document order (the chain is linear).
Eigen::Isometry3d ComposeJointOrigins(const std::string& urdf, int* joints) {
  static const std::regex kOrigin(
      R"re(<joint[^>]*>.*?<origin xyz="([-\d.e]+) ([-\d.e]+) ([-\d.e]+)" rpy="([-\d.e]+) ([-\d.e]+) ([-\d.e]+)"/></joint>)re");
  Eigen::Isometry3d chain = Eigen::Isometry3d::Identity();
  *joints = 0;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), kOrigin);
       it != std::sregex_iterator(); ++it) {
    const auto value = [&](int group) { return std::stod((*it)[group].str()); };
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.translate(Eigen::Vector3d(value(1), value(2), value(3)));
    step.rotate(Eigen::AngleAxisd(value(6), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(value(5), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(value(4), Eigen::Vector3d::UnitX()));
    chain = chain * step;
    ++*joints;
  }
  return chain;
}

TEST(RobotDescriptionTest, NamesTheTfFramesOfTheRobot) {
  const std::string urdf = RobotDescriptionUrdf(DefaultArm(), "arm1");
  EXPECT_NE(urdf.find("<robot name=\"arm1\">"), std::string::npos);
  for (int frame = 0; frame <= telemetry::kLinkTransformCount; ++frame) {
    const std::string link =
        "<link name=\"arm1/" + std::string(telemetry::LinkFrameName(frame)) + "\"";
    EXPECT_NE(urdf.find(link), std::string::npos) << link;
  }
  EXPECT_EQ(RobotDescriptionParameter("arm1"), "/arm1/robot_description");
}

TEST(RobotDescriptionTest, JointOriginsComposeToTheZeroPoseForwardKinematics) {
  const kinematics::ArmModel arm = DefaultArm();
  int joints = 0;
  const Eigen::Isometry3d chain = ComposeJointOrigins(RobotDescriptionUrdf(arm, "arm1"), &joints);
  EXPECT_EQ(joints, telemetry::kLinkTransformCount);
  const Eigen::Isometry3d expected = arm.ForwardFrame(kinematics::JointVector::Zero());
  EXPECT_TRUE(chain.translation().isApprox(expected.translation(), 1e-5))
      << chain.translation().transpose() << " vs " << expected.translation().transpose();
  EXPECT_TRUE(chain.rotation().isApprox(expected.rotation(), 1e-5));
}

TEST(RobotDescriptionTest, DrawsEachLinkWithNonzeroLength) {
  const std::string urdf = RobotDescriptionUrdf(DefaultArm(), "arm1");
  const std::regex cylinder(R"re(<cylinder radius="[\d.]+" length="([\d.]+)"/>)re");
  int cylinders = 0;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), cylinder);
       it != std::sregex_iterator(); ++it) {
    EXPECT_GT(std::stod((*it)[1].str()), 0.0);
    ++cylinders;
  }
  EXPECT_GE(cylinders, 3) << urdf;
}

TEST(RobotDescriptionTest, EscapesTheRobotIdForXml) {
  const std::string urdf = RobotDescriptionUrdf(DefaultArm(), "a<b&c");
  EXPECT_NE(urdf.find("a&lt;b&amp;c/base"), std::string::npos);
  EXPECT_EQ(urdf.find("a<b"), std::string::npos);
}

}  // namespace
}  // namespace handpick::foxglove_bridge
