// Semantic validation of the arm config: every bad parameter is refused by field name.
#include "shared/kinematics/arm_config_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "shared/config/config_loader.h"
#include "shared/kinematics/arm_model.h"

namespace handpick::kinematics {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

class ArmConfigValidationTest : public ::testing::Test {
 protected:
  // The fields named by the issues of the current config.
  std::vector<std::string> IssueFields() const {
    std::vector<std::string> fields;
    for (const auto& issue : ValidateArmConfig(config_)) fields.push_back(issue.field);
    return fields;
  }

  config::ArmConfig config_ = config::LoadRobotConfig(std::nullopt).arm();
};

TEST_F(ArmConfigValidationTest, TheSeedArmIsValid) {
  EXPECT_THAT(ValidateArmConfig(config_), IsEmpty());
}

TEST_F(ArmConfigValidationTest, WaistTwistMustBeNinetyDegrees) {
  config_.mutable_waist()->set_alpha_deg(0);
  const auto issues = ValidateArmConfig(config_);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "arm.waist.alpha_deg");
  EXPECT_THAT(issues[0].reason, AllOf(HasSubstr("0"), HasSubstr("90")));
}

TEST_F(ArmConfigValidationTest, LaterJointsMustHaveNoTwist) {
  config_.mutable_elbow()->set_alpha_deg(90);
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.elbow.alpha_deg"));
}

TEST_F(ArmConfigValidationTest, LaterJointsMustHaveNoOffset) {
  config_.mutable_shoulder()->set_d_m(0.02);
  config_.mutable_wrist_pitch()->set_d_m(-0.01);
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.shoulder.d_m", "arm.wrist_pitch.d_m"));
}

TEST_F(ArmConfigValidationTest, ShoulderAndElbowLinksNeedALength) {
  config_.mutable_shoulder()->set_a_m(0);
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.shoulder.a_m"));
  config_.mutable_shoulder()->set_a_m(0.2);
  config_.mutable_elbow()->set_a_m(0);
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.elbow.a_m"));
}

TEST_F(ArmConfigValidationTest, EveryJointMustBePresent) {
  config_.clear_wrist_pitch();
  const auto issues = ValidateArmConfig(config_);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "arm.wrist_pitch");
  EXPECT_THAT(issues[0].reason, HasSubstr("missing"));
}

TEST_F(ArmConfigValidationTest, JointRangeMustNotBeEmpty) {
  config_.mutable_elbow()->set_min_deg(0);
  config_.mutable_elbow()->set_max_deg(0);
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.elbow.max_deg"));
}

TEST_F(ArmConfigValidationTest, NonFiniteNumbersAreRefused) {
  config_.mutable_shoulder()->set_min_deg(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.shoulder"));
}

TEST_F(ArmConfigValidationTest, SomeMotionWeightMustCount) {
  for (auto* joint : {config_.mutable_waist(), config_.mutable_shoulder(), config_.mutable_elbow(),
                      config_.mutable_wrist_pitch()}) {
    joint->set_motion_weight(0);
  }
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.waist.motion_weight"));
}

TEST_F(ArmConfigValidationTest, WristRadiusLimitMustLeaveSomethingReachable) {
  config_.mutable_interference()->set_min_wrist_radius_m(0.5);
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.interference.min_wrist_radius_m"));
}

TEST_F(ArmConfigValidationTest, EveryIssueIsReportedAtOnce) {
  config_.mutable_waist()->set_alpha_deg(-90);
  config_.mutable_elbow()->set_d_m(0.01);
  config_.mutable_wrist_pitch()->set_max_deg(-150);
  EXPECT_THAT(IssueFields(), UnorderedElementsAre("arm.waist.alpha_deg", "arm.elbow.d_m",
                                                  "arm.wrist_pitch.max_deg"));
}

TEST_F(ArmConfigValidationTest, ModelConstructionThrowsTheIssues) {
  config_.mutable_elbow()->set_alpha_deg(45);
  try {
    ArmModel::FromConfig(config_);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& error) {
    ASSERT_EQ(error.issues().size(), 1u);
    EXPECT_THAT(error.what(), HasSubstr("arm.elbow.alpha_deg"));
  }
}

}  // namespace
}  // namespace handpick::kinematics
