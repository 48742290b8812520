// handpick-dxl's pure checks: which written values the control table accepts (SI and raw),
// and the calibration arithmetic (offset, direction, limits, the kinematic check).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "robot_server/tools/dxl/joint_calibration.h"
#include "robot_server/tools/dxl/write_check.h"
#include "shared/config/config_loader.h"

namespace handpick::dxl_tool {
namespace {

using ::testing::HasSubstr;

const dxl::ServoModel& Mx28() { return *dxl::FindModel("mx28-p1"); }
const dxl::ServoModel& Ax12() { return *dxl::FindModel("ax12a"); }
const dxl::ControlItem& ItemOf(const dxl::ServoModel& model, const char* name) {
  return *model.FindByName(name);
}

TEST(WriteCheckTest, SiValuesOutsideTheTableAreRefusedWithTheirRawValue) {
  const CheckedValue ten = CheckWriteValue(Mx28(), ItemOf(Mx28(), "goal_position"), "10", false);
  EXPECT_FALSE(ten.raw);
  EXPECT_THAT(ten.refusal, HasSubstr("(raw 6519) is out of range"));
  EXPECT_THAT(ten.refusal, HasSubstr("raw 0 … 4095"));
  EXPECT_EQ(CheckWriteValue(Mx28(), ItemOf(Mx28(), "goal_position"), "3.14159", false).raw, 2048u);
  for (const char* bad : {"-0.1", "nan", "inf", "1e9", "abc", "1.0x"}) {
    EXPECT_FALSE(CheckWriteValue(Mx28(), ItemOf(Mx28(), "goal_position"), bad, false).raw) << bad;
  }
  EXPECT_FALSE(CheckWriteValue(Mx28(), ItemOf(Mx28(), "moving_speed"), "1000", false).raw);
  EXPECT_FALSE(CheckWriteValue(Ax12(), ItemOf(Ax12(), "max_voltage_limit"), "20", false).raw);
  EXPECT_EQ(CheckWriteValue(Ax12(), ItemOf(Ax12(), "max_voltage_limit"), "14", false).raw, 140u);
}

TEST(WriteCheckTest, RawValuesAreHeldToTheItemsRange) {
  EXPECT_FALSE(CheckWriteValue(Mx28(), ItemOf(Mx28(), "id"), "300", true).raw);
  EXPECT_FALSE(CheckWriteValue(Mx28(), ItemOf(Mx28(), "id"), "253", true).raw);
  EXPECT_EQ(CheckWriteValue(Mx28(), ItemOf(Mx28(), "id"), "252", true).raw, 252u);
  EXPECT_FALSE(CheckWriteValue(Ax12(), ItemOf(Ax12(), "goal_position"), "1024", true).raw);
  EXPECT_FALSE(CheckWriteValue(Mx28(), ItemOf(Mx28(), "torque_enable"), "2", true).raw);
  EXPECT_FALSE(CheckWriteValue(Mx28(), ItemOf(Mx28(), "goal_position"), "-1", true).raw);
  EXPECT_FALSE(CheckWriteValue(Mx28(), ItemOf(Mx28(), "goal_position"), "1.5", true).raw);
  const CheckedValue read_only =
      CheckWriteValue(Mx28(), ItemOf(Mx28(), "present_position"), "1", true);
  EXPECT_THAT(read_only.refusal, HasSubstr("read-only"));
}

TEST(WriteCheckTest, OnlyStandardBaudRatesAreAccepted) {
  const auto& mx28_p2 = *dxl::FindModel("mx28-p2");
  EXPECT_EQ(CheckWriteValue(Mx28(), ItemOf(Mx28(), "baud_rate"), "57600", false).raw, 34u);
  EXPECT_EQ(CheckWriteValue(mx28_p2, ItemOf(mx28_p2, "baud_rate"), "57600", false).raw, 1u);
  const CheckedValue odd = CheckWriteValue(Mx28(), ItemOf(Mx28(), "baud_rate"), "12345", false);
  EXPECT_FALSE(odd.raw);
  EXPECT_THAT(odd.refusal, HasSubstr("use one of 9600, 19200, 57600"));
  EXPECT_FALSE(CheckWriteValue(mx28_p2, ItemOf(mx28_p2, "baud_rate"), "19200", false).raw);
}

TEST(ControlTableRangeTest, EepromItemsArePersistentRamItemsNot) {
  for (const dxl::ServoModel* model : dxl::AllModels()) {
    EXPECT_TRUE(dxl::IsPersistent(*model, model->Get(dxl::Item::kId))) << model->name;
    EXPECT_TRUE(dxl::IsPersistent(*model, model->Get(dxl::Item::kBaudRate))) << model->name;
    EXPECT_FALSE(dxl::IsPersistent(*model, model->Get(dxl::Item::kGoalPosition))) << model->name;
    EXPECT_EQ(dxl::AcceptedRange(*model, model->Get(dxl::Item::kGoalPosition)).max,
              static_cast<std::uint32_t>(model->position_ticks - 1));
  }
}

kinematics::ArmModel SeedArm() {
  return kinematics::ArmModel::FromConfig(config::LoadRobotConfig(std::nullopt).arm());
}

TEST(JointCalibrationTest, OffsetDirectionAndLimitsFromTheTwoPoses) {
  const kinematics::ArmModel arm = SeedArm();
  std::string problem;
  // Shoulder: 0° … 180°, zero at 1024, turned +1024 ticks (90°) to the check pose.
  const auto shoulder = CalibrateJoint(Mx28(), arm.joint(1), 90, {1024, 2048}, &problem);
  ASSERT_TRUE(shoulder) << problem;
  EXPECT_EQ(shoulder->zero_offset_ticks, 1024);
  EXPECT_EQ(shoulder->direction, 1);
  EXPECT_EQ(shoulder->min_position_ticks, 1024);
  EXPECT_EQ(shoulder->max_position_ticks, 3072);
  EXPECT_FALSE(shoulder->limits_clamped);
  // Elbow mounted mirrored: the check pose's -90° turned the servo to higher ticks.
  const auto elbow = CalibrateJoint(Mx28(), arm.joint(2), -90, {2048, 3072}, &problem);
  ASSERT_TRUE(elbow);
  EXPECT_EQ(elbow->direction, -1);
  EXPECT_NEAR(elbow->check_angle_deg, -90, 1e-9);
  EXPECT_EQ(elbow->min_position_ticks, 2048);
  EXPECT_EQ(elbow->max_position_ticks, 3754);  // 150° past zero
  // Waist ±180° from 2148 does not fit a 360° servo: clamped to its last tick.
  const auto waist = CalibrateJoint(Mx28(), arm.joint(0), 90, {2148, 3172}, &problem);
  ASSERT_TRUE(waist);
  EXPECT_TRUE(waist->limits_clamped);
  EXPECT_EQ(waist->max_position_ticks, 4095);
  EXPECT_EQ(waist->min_position_ticks, 100);
}

TEST(JointCalibrationTest, AJointThatBarelyTurnedIsRefused) {
  std::string problem;
  EXPECT_FALSE(CalibrateJoint(Ax12(), SeedArm().joint(3), -90, {512, 420}, &problem));
  EXPECT_THAT(problem, HasSubstr("turned only -27°"));
}

TEST(JointCalibrationTest, KinematicCheckMeasuresTheGripperMiss) {
  const kinematics::ArmModel arm = SeedArm();
  EXPECT_NEAR(CheckPoseMismatchM(arm, kCheckPoseDeg), 0, 1e-12);
  // Elbow at -60° instead of -90°: forearm and hand (179 + 140 mm) swing 30° — over 10 cm.
  EXPECT_GT(CheckPoseMismatchM(arm, {90, 90, -60, -90}), 0.1);
  EXPECT_LT(CheckPoseMismatchM(arm, {90, 90, -90.5, -90}), 0.005);
}

}  // namespace
}  // namespace handpick::dxl_tool
