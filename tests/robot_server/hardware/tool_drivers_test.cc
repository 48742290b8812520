#include "robot_server/hardware/tool_drivers/tool_drivers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "robot_server/hardware/tool_drivers/sim_tool_outputs.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_factory.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware {
namespace {

using std::chrono::milliseconds;
using ::testing::HasSubstr;
using ::testing::Return;

config::ToolDriversConfig DefaultTools() { return config::LoadRobotConfig(std::nullopt).tools(); }

class SimToolDriversTest : public ::testing::Test {
 protected:
  SimToolDriversTest() {
    auto outputs = std::make_unique<SimToolOutputs>(config_);
    sim_ = outputs.get();
    drivers_ = std::make_unique<ToolDrivers>(config_, std::move(outputs), "sim");
  }
  ToolClock::time_point At(int ms) const { return t0_ + milliseconds(ms); }

  config::ToolDriversConfig config_ = DefaultTools();
  SimToolOutputs* sim_ = nullptr;
  std::unique_ptr<ToolDrivers> drivers_;
  const ToolClock::time_point t0_ = ToolClock::time_point{} + std::chrono::hours(1);
};

TEST_F(SimToolDriversTest, CommandsBeforeOpenAreRefused) {
  EXPECT_EQ(drivers_->SetGripperAngle(90), ToolStatus::kWrongState);
  EXPECT_EQ(drivers_->SetWristTwistAngle(90), ToolStatus::kWrongState);
  EXPECT_EQ(drivers_->SetCutter(true, t0_), ToolStatus::kWrongState);
  EXPECT_THAT(std::string(drivers_->last_error()), HasSubstr("Open()"));
  EXPECT_FALSE(drivers_->state().open);
}

TEST_F(SimToolDriversTest, OpenStartsAtTheInitialAnglesOnce) {
  ASSERT_EQ(drivers_->Open(t0_), ToolStatus::kOk);
  EXPECT_EQ(drivers_->Open(t0_), ToolStatus::kWrongState);
  const ToolsState state = drivers_->state();
  EXPECT_TRUE(state.open);
  EXPECT_DOUBLE_EQ(state.gripper_command_deg, 40.0);
  EXPECT_NEAR(state.gripper_pulse_us, 500.0 + 40.0 * 2000.0 / 270.0, 1e-9);
  EXPECT_DOUBLE_EQ(state.wrist_twist_pulse_us, 1500.0);
  EXPECT_FALSE(state.cutter_on);
  ASSERT_TRUE(state.has_simulation);
  EXPECT_DOUBLE_EQ(state.simulated.wrist_twist_deg, 135.0);
  EXPECT_EQ(drivers_->name(), "sim");
}

TEST_F(SimToolDriversTest, AnglesOutsideTheLimitsOrNaNAreRejected) {
  ASSERT_EQ(drivers_->Open(t0_), ToolStatus::kOk);
  EXPECT_EQ(drivers_->SetGripperAngle(std::numeric_limits<double>::quiet_NaN()),
            ToolStatus::kInvalidArgument);
  EXPECT_THAT(std::string(drivers_->last_error()), HasSubstr("tools.gripper"));
  EXPECT_EQ(drivers_->SetGripperAngle(-0.1), ToolStatus::kInvalidArgument);
  EXPECT_EQ(drivers_->SetWristTwistAngle(270.1), ToolStatus::kInvalidArgument);
  EXPECT_THAT(std::string(drivers_->last_error()), HasSubstr("tools.wrist_twist"));
  EXPECT_DOUBLE_EQ(drivers_->state().wrist_twist_command_deg, 135.0);
  EXPECT_EQ(drivers_->SetWristTwistAngle(270.0), ToolStatus::kOk);
  EXPECT_DOUBLE_EQ(drivers_->state().wrist_twist_pulse_us, 2500.0);
  EXPECT_TRUE(drivers_->last_error().empty());
}

TEST_F(SimToolDriversTest, ServosSlewAtTheRatedSpeed) {
  ASSERT_EQ(drivers_->Open(t0_), ToolStatus::kOk);
  ASSERT_EQ(drivers_->SetWristTwistAngle(225), ToolStatus::kOk);  // 90° at 375°/s = 0.24 s
  ASSERT_EQ(drivers_->Update(At(100)), ToolStatus::kOk);
  EXPECT_NEAR(drivers_->state().simulated.wrist_twist_deg, 135.0 + 37.5, 1e-6);
  ASSERT_EQ(drivers_->Update(At(300)), ToolStatus::kOk);
  EXPECT_NEAR(drivers_->state().simulated.wrist_twist_deg, 225.0, 1e-9);
  EXPECT_NEAR(drivers_->state().simulated.gripper_deg, 40.0, 1e-9);
}

TEST_F(SimToolDriversTest, CutterSpinsUpAndDown) {
  ASSERT_EQ(drivers_->Open(t0_), ToolStatus::kOk);
  ASSERT_EQ(drivers_->SetCutter(true, t0_), ToolStatus::kOk);
  drivers_->Update(At(150));
  EXPECT_NEAR(drivers_->state().simulated.cutter_speed_fraction, 0.5, 1e-6);
  drivers_->Update(At(400));
  EXPECT_DOUBLE_EQ(drivers_->state().simulated.cutter_speed_fraction, 1.0);
  ASSERT_EQ(drivers_->SetCutter(false, At(400)), ToolStatus::kOk);
  drivers_->Update(At(550));
  EXPECT_NEAR(drivers_->state().simulated.cutter_speed_fraction, 0.5, 1e-6);
}

TEST_F(SimToolDriversTest, CutterIsSwitchedOffAtItsMaximumOnTimeAndLatched) {
  ASSERT_EQ(drivers_->Open(t0_), ToolStatus::kOk);
  ASSERT_EQ(drivers_->SetCutter(true, t0_), ToolStatus::kOk);
  EXPECT_EQ(drivers_->state().cutter_deadline, At(3000));
  ASSERT_EQ(drivers_->SetCutter(true, At(2000)), ToolStatus::kOk);
  EXPECT_EQ(drivers_->state().cutter_deadline, At(3000)) << "a repeated on extended the deadline";
  EXPECT_EQ(drivers_->Update(At(2999)), ToolStatus::kOk);
  EXPECT_TRUE(drivers_->state().cutter_on);
  EXPECT_EQ(drivers_->Update(At(3000)), ToolStatus::kCutterTimeLimit);
  EXPECT_FALSE(drivers_->state().cutter_on);
  EXPECT_TRUE(drivers_->state().cutter_time_limited);
  EXPECT_THAT(std::string(drivers_->last_error()), HasSubstr("cutter_max_on_s"));
  EXPECT_EQ(drivers_->Update(At(3010)), ToolStatus::kOk);
  EXPECT_EQ(drivers_->SetCutter(true, At(3100)), ToolStatus::kCutterTimeLimit);
  EXPECT_FALSE(drivers_->state().cutter_on);
  ASSERT_EQ(drivers_->SetCutter(false, At(3200)), ToolStatus::kOk);
  ASSERT_EQ(drivers_->SetCutter(true, At(4000)), ToolStatus::kOk);
  EXPECT_EQ(drivers_->state().cutter_deadline, At(7000));
}

TEST_F(SimToolDriversTest, InjectedFaultsShowInTheState) {
  ASSERT_EQ(drivers_->Open(t0_), ToolStatus::kOk);
  sim_->SetFaults({.gripper_stuck = true, .cutter_jammed = true});
  ASSERT_EQ(drivers_->SetGripperAngle(150), ToolStatus::kOk);
  ASSERT_EQ(drivers_->SetCutter(true, t0_), ToolStatus::kOk);
  drivers_->Update(At(1000));
  EXPECT_DOUBLE_EQ(drivers_->state().simulated.gripper_deg, 40.0);
  EXPECT_DOUBLE_EQ(drivers_->state().simulated.cutter_speed_fraction, 0.0);
  EXPECT_TRUE(drivers_->state().cutter_on);
  sim_->SetFaults({.outputs_fail = true});
  EXPECT_EQ(drivers_->SetGripperAngle(100), ToolStatus::kIoError);
  EXPECT_THAT(std::string(drivers_->last_error()), HasSubstr("fault injection"));
  EXPECT_DOUBLE_EQ(drivers_->state().gripper_command_deg, 150.0);
}

TEST_F(SimToolDriversTest, CloseStopsTheCutterAndRefusesCommands) {
  ASSERT_EQ(drivers_->Open(t0_), ToolStatus::kOk);
  ASSERT_EQ(drivers_->SetCutter(true, t0_), ToolStatus::kOk);
  drivers_->Close();
  drivers_->Close();
  EXPECT_FALSE(drivers_->state().open);
  EXPECT_FALSE(drivers_->state().cutter_on);
  EXPECT_DOUBLE_EQ(drivers_->state().simulated.cutter_speed_fraction, 0.0);
  EXPECT_EQ(drivers_->SetGripperAngle(90), ToolStatus::kWrongState);
  EXPECT_EQ(drivers_->Open(At(10)), ToolStatus::kOk);
}

class MockToolOutputs : public ToolOutputsInterface {
 public:
  MOCK_METHOD(bool, Open, (double, double), (override));
  MOCK_METHOD(bool, WritePulse, (ToolServo, double), (override));
  MOCK_METHOD(bool, WriteCutter, (bool), (override));
  MOCK_METHOD(void, Close, (), (override));
  MOCK_METHOD(std::string_view, last_error, (), (const, override));
};

TEST(ToolDriversSafetyTest, FailedCutterSwitchOffIsRetriedOnEveryUpdate) {
  const auto config = DefaultTools();
  auto outputs = std::make_unique<::testing::NiceMock<MockToolOutputs>>();
  auto* mock = outputs.get();
  ON_CALL(*mock, Open).WillByDefault(Return(true));
  ON_CALL(*mock, WriteCutter).WillByDefault(Return(true));
  ON_CALL(*mock, last_error).WillByDefault(Return("cannot set GPIO line 17"));
  ToolDrivers drivers(config, std::move(outputs), "mock");
  const auto t0 = ToolClock::time_point{};
  ASSERT_EQ(drivers.Open(t0), ToolStatus::kOk);
  ASSERT_EQ(drivers.SetCutter(true, t0), ToolStatus::kOk);
  {
    ::testing::InSequence order;
    EXPECT_CALL(*mock, WriteCutter(false)).WillOnce(Return(false));
    EXPECT_CALL(*mock, WriteCutter(false)).WillOnce(Return(false));
    EXPECT_CALL(*mock, WriteCutter(false)).WillOnce(Return(true));
  }
  EXPECT_EQ(drivers.Update(t0 + std::chrono::seconds(3)), ToolStatus::kIoError);
  EXPECT_THAT(std::string(drivers.last_error()), HasSubstr("GPIO line 17"));
  EXPECT_TRUE(drivers.state().cutter_on);
  EXPECT_EQ(drivers.Update(t0 + std::chrono::milliseconds(3010)), ToolStatus::kIoError);
  EXPECT_EQ(drivers.Update(t0 + std::chrono::milliseconds(3020)), ToolStatus::kCutterTimeLimit);
  EXPECT_FALSE(drivers.state().cutter_on);
}

TEST(ToolDriversFactoryTest, DefaultsBuildTheSimBackend) {
  const auto drivers = MakeToolDrivers(DefaultTools());
  EXPECT_EQ(drivers->name(), "sim");
  EXPECT_EQ(drivers->Open(ToolClock::now()), ToolStatus::kOk);
}

TEST(ToolDriversFactoryTest, UnknownBackendIsRefusedNamingTheField) {
  auto config = DefaultTools();
  config.set_backend("i2c");
  try {
    MakeToolDrivers(config);
    FAIL() << "an unknown backend was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("tools.backend"));
    EXPECT_THAT(error.what(), HasSubstr("\"linux\""));
  }
}

}  // namespace
}  // namespace handpick::hardware
