#include "robot_server/hardware/sim/sim_joint_bus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "tests/robot_server/hardware/sim_test_support.h"

namespace handpick::hardware {
namespace {

using testing::DefaultBusConfig;
using testing::GoalsAt;
using testing::PowerUp;

constexpr double kPi = std::numbers::pi;
constexpr std::size_t kShoulder = static_cast<std::size_t>(Joint::kShoulder);
constexpr std::size_t kElbow = static_cast<std::size_t>(Joint::kElbow);
constexpr std::size_t kWrist = static_cast<std::size_t>(Joint::kWristPitch);
constexpr std::size_t kWaist = static_cast<std::size_t>(Joint::kWaist);
constexpr double kMx28MaxSpeed = 55.0 * 2.0 * kPi / 60.0;

class SimJointBusTest : public ::testing::Test {
 protected:
  JointFeedbacks Read(BusStatus expected = BusStatus::kOk) {
    JointFeedbacks feedback{};
    EXPECT_EQ(bus_.ReadStates(&feedback), expected);
    return feedback;
  }
  // Drives every joint to `positions` and waits until they are there.
  void MoveTo(const std::array<double, kJointCount>& positions) {
    ASSERT_EQ(bus_.WriteGoals(GoalsAt(positions)), BusStatus::kOk);
    bus_.Advance(2.0);
  }

  config::ServoBusConfig config_ = DefaultBusConfig();
  SimJointBus bus_{config_, ArmGeometry{}};
};

TEST_F(SimJointBusTest, UnconfiguredRefusesEverythingButConfigureAndClose) {
  JointFeedbacks feedback{};
  EXPECT_EQ(bus_.state(), BusState::kUnconfigured);
  EXPECT_EQ(bus_.SetTorque(true), BusStatus::kWrongState);
  EXPECT_EQ(bus_.SetTorque(false), BusStatus::kWrongState);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0, 0, 0, 0})), BusStatus::kWrongState);
  EXPECT_EQ(bus_.ReadStates(&feedback), BusStatus::kWrongState);
  bus_.Close();
  EXPECT_EQ(bus_.state(), BusState::kUnconfigured);
  EXPECT_EQ(bus_.name(), "sim");
}

TEST_F(SimJointBusTest, ConfiguredAllowsReadsButNoGoalsAndNoSecondConfigure) {
  ASSERT_EQ(bus_.Configure(), BusStatus::kOk);
  EXPECT_EQ(bus_.state(), BusState::kConfigured);
  EXPECT_EQ(bus_.Configure(), BusStatus::kWrongState);
  EXPECT_EQ(bus_.SetTorque(false), BusStatus::kWrongState);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0, 0, 0, 0})), BusStatus::kWrongState);
  Read();
  JointFeedbacks* none = nullptr;
  EXPECT_EQ(bus_.ReadStates(none), BusStatus::kInvalidArgument);
  bus_.Close();
  EXPECT_EQ(bus_.state(), BusState::kUnconfigured);
}

TEST_F(SimJointBusTest, TorqueOnAcceptsGoalsAndRefusesRepeatedTransitions) {
  ASSERT_TRUE(PowerUp(bus_));
  EXPECT_EQ(bus_.state(), BusState::kTorqueOn);
  EXPECT_EQ(bus_.SetTorque(true), BusStatus::kWrongState);
  EXPECT_EQ(bus_.Configure(), BusStatus::kWrongState);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0.1, 0.1, -0.1, 0.1})), BusStatus::kOk);
  EXPECT_EQ(bus_.SetTorque(false), BusStatus::kOk);
  EXPECT_EQ(bus_.state(), BusState::kConfigured);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0, 0, 0, 0})), BusStatus::kWrongState);
  ASSERT_EQ(bus_.SetTorque(true), BusStatus::kOk);
  bus_.Close();
  EXPECT_EQ(bus_.state(), BusState::kUnconfigured);
  EXPECT_EQ(bus_.Configure(), BusStatus::kOk);
}

TEST_F(SimJointBusTest, ConfigureReportsAServoThatDoesNotAnswerPing) {
  bus_.SetJointFaults(Joint::kElbow, {.unresponsive = true});
  EXPECT_EQ(bus_.Configure(), BusStatus::kNotFound);
  EXPECT_EQ(bus_.state(), BusState::kUnconfigured);
}

TEST_F(SimJointBusTest, MovesAtTheGoalSpeedAndStopsAtTheGoal) {
  ASSERT_TRUE(PowerUp(bus_));
  JointGoals goals = GoalsAt({0, 1.0, 0, 0});
  goals[kShoulder].speed_rad_s = 0.5;
  ASSERT_EQ(bus_.WriteGoals(goals), BusStatus::kOk);
  bus_.Advance(1.0);
  auto feedback = Read();
  EXPECT_NEAR(feedback[kShoulder].position_rad, 0.5, 1e-9);
  EXPECT_NEAR(feedback[kShoulder].velocity_rad_s, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(feedback[kShoulder].goal_rad, 1.0);
  EXPECT_NEAR(feedback[kWaist].position_rad, 0.0, 1e-12);
  bus_.Advance(1.5);
  feedback = Read();
  EXPECT_NEAR(feedback[kShoulder].position_rad, 1.0, 1e-9);
  EXPECT_NEAR(feedback[kShoulder].velocity_rad_s, 0.0, 1e-9);
}

TEST_F(SimJointBusTest, ZeroOrExcessiveSpeedMeansTheServosMaximum) {
  ASSERT_TRUE(PowerUp(bus_));
  JointGoals goals = GoalsAt({2.0, 2.0, 0, 0});
  goals[kWaist].speed_rad_s = 0;
  goals[kShoulder].speed_rad_s = 1000;
  ASSERT_EQ(bus_.WriteGoals(goals), BusStatus::kOk);
  bus_.Advance(0.1);
  const auto feedback = Read();
  EXPECT_NEAR(feedback[kWaist].position_rad, 0.1 * kMx28MaxSpeed, 1e-9);
  EXPECT_NEAR(feedback[kShoulder].position_rad, 0.1 * kMx28MaxSpeed, 1e-9);
}

TEST_F(SimJointBusTest, InjectedClockDrivesTheModel) {
  double now_s = 100.0;
  SimJointBus bus(config_, ArmGeometry{}, [&now_s] { return now_s; });
  ASSERT_TRUE(PowerUp(bus));
  JointGoals goals = GoalsAt({0, 1.0, 0, 0});
  goals[kShoulder].speed_rad_s = 0.25;
  ASSERT_EQ(bus.WriteGoals(goals), BusStatus::kOk);
  now_s += 2.0;
  JointFeedbacks feedback{};
  ASSERT_EQ(bus.ReadStates(&feedback), BusStatus::kOk);
  EXPECT_NEAR(feedback[kShoulder].position_rad, 0.5, 1e-9);
  ASSERT_EQ(bus.ReadStates(&feedback), BusStatus::kOk);
  EXPECT_NEAR(feedback[kShoulder].position_rad, 0.5, 1e-9) << "no time passed, no motion";
}

TEST_F(SimJointBusTest, RejectsInvalidGoalsWithoutApplyingAny) {
  ASSERT_TRUE(PowerUp(bus_));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const JointTravel wrist = bus_.travel(Joint::kWristPitch);
  EXPECT_NEAR(wrist.min_rad, -150.0 * kPi / 180.0, 1e-9);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0.5, nan, 0, 0})), BusStatus::kInvalidArgument);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0.5, inf, 0, 0})), BusStatus::kInvalidArgument);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0.5, 0, 0, wrist.max_rad + 0.01})),
            BusStatus::kInvalidArgument);
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({3.2, 0, 0, 0})), BusStatus::kInvalidArgument);
  JointGoals goals = GoalsAt({0.5, 0, 0, 0});
  goals[kElbow].speed_rad_s = -1;
  EXPECT_EQ(bus_.WriteGoals(goals), BusStatus::kInvalidArgument);
  goals[kElbow].speed_rad_s = nan;
  EXPECT_EQ(bus_.WriteGoals(goals), BusStatus::kInvalidArgument);
  bus_.Advance(1.0);
  EXPECT_NEAR(Read()[kWaist].position_rad, 0.0, 1e-12) << "a rejected write moved a joint";
  EXPECT_EQ(bus_.WriteGoals(GoalsAt({0.5, 0, 0, wrist.max_rad})), BusStatus::kOk);
}

TEST_F(SimJointBusTest, GravityLoadHasThePlausibleSignAndSize) {
  ASSERT_TRUE(PowerUp(bus_));
  auto horizontal = Read();  // all joints 0: the arm stretched out forward
  EXPECT_GT(horizontal[kShoulder].load, 0.3);
  EXPECT_LT(horizontal[kShoulder].load, 1.0);
  EXPECT_GT(horizontal[kElbow].load, 0.1);
  EXPECT_LT(horizontal[kElbow].load, horizontal[kShoulder].load);
  EXPECT_GT(horizontal[kWrist].load, 0.05);
  EXPECT_NEAR(horizontal[kWaist].load, 0.0, 1e-9);
  MoveTo({0, kPi / 2, 0, 0});  // straight up: no lever arm
  EXPECT_NEAR(Read()[kShoulder].load, 0.0, 0.01);
  MoveTo({0, 3.0, 0, 0});  // stretched out backward: the load reverses
  const double backward = horizontal[kShoulder].load * std::cos(3.0);
  EXPECT_NEAR(Read()[kShoulder].load, backward, 0.01);
  bus_.SetPayloadMassKg(0.05);  // a small fruit at the tip
  EXPECT_LT(Read()[kShoulder].load, backward - 0.05);
}

TEST_F(SimJointBusTest, TorqueOffCarriesNoLoad) {
  ASSERT_EQ(bus_.Configure(), BusStatus::kOk);
  EXPECT_DOUBLE_EQ(Read()[kShoulder].load, 0.0);
}

TEST_F(SimJointBusTest, HoldingTheArmWarmsTheShoulderWithoutOverheating) {
  ASSERT_TRUE(PowerUp(bus_));
  bus_.Advance(3000.0);
  const auto feedback = Read();
  EXPECT_GT(feedback[kShoulder].temperature_c, 40.0);
  EXPECT_LT(feedback[kShoulder].temperature_c, 70.0);
  EXPECT_LT(feedback[kWaist].temperature_c, feedback[kShoulder].temperature_c);
  EXPECT_EQ(feedback[kShoulder].error_bits, 0);
}

TEST_F(SimJointBusTest, StalledJointOverloadsThenOverheatsThenCools) {
  ASSERT_TRUE(PowerUp(bus_));
  bus_.SetJointFaults(Joint::kElbow, {.stuck = true});
  ASSERT_EQ(bus_.WriteGoals(GoalsAt({0, 0, -0.5, 0})), BusStatus::kOk);
  bus_.Advance(60.0);
  auto feedback = Read(BusStatus::kServoError);
  EXPECT_DOUBLE_EQ(feedback[kElbow].position_rad, 0.0);
  EXPECT_DOUBLE_EQ(feedback[kElbow].load, -1.0);
  EXPECT_EQ(feedback[kElbow].error_bits, kErrorOverload);
  EXPECT_LT(feedback[kElbow].temperature_c, 70.0);
  bus_.Advance(900.0);
  feedback = Read(BusStatus::kServoError);
  EXPECT_GT(feedback[kElbow].temperature_c, 70.0);
  EXPECT_EQ(feedback[kElbow].error_bits, kErrorOverload | kErrorOverheating);
  EXPECT_EQ(feedback[kElbow].last_status, BusStatus::kServoError);
  EXPECT_FALSE(feedback[kElbow].stale);
  EXPECT_EQ(feedback[kElbow].servo_errors, 2u);
  ASSERT_EQ(bus_.SetTorque(false), BusStatus::kOk);
  bus_.ClearFaults();
  bus_.Advance(1500.0);
  feedback = Read();
  EXPECT_LT(feedback[kElbow].temperature_c, 30.0);
  EXPECT_EQ(feedback[kElbow].error_bits, 0);
}

TEST_F(SimJointBusTest, UnresponsiveServoTimesOutKeepsStaleValuesAndFaults) {
  ASSERT_TRUE(PowerUp(bus_));
  const auto before = Read();
  bus_.SetJointFaults(Joint::kShoulder, {.unresponsive = true});
  ASSERT_EQ(bus_.WriteGoals(GoalsAt({0.3, 0.3, 0, 0})), BusStatus::kOk);
  bus_.Advance(1.0);
  const auto limit = config_.max_consecutive_failures();
  JointFeedbacks feedback{};
  for (std::uint32_t i = 1; i <= limit; ++i) {
    feedback = Read(BusStatus::kTimeout);
    EXPECT_EQ(feedback[kShoulder].consecutive_failures, i);
    EXPECT_EQ(feedback[kShoulder].faulted, i >= limit);
  }
  EXPECT_TRUE(feedback[kShoulder].stale);
  EXPECT_EQ(feedback[kShoulder].last_status, BusStatus::kTimeout);
  EXPECT_EQ(feedback[kShoulder].timeouts, limit);
  EXPECT_DOUBLE_EQ(feedback[kShoulder].position_rad, before[kShoulder].position_rad);
  EXPECT_DOUBLE_EQ(bus_.truth(Joint::kShoulder).position_rad, 0.0) << "missed the sync write";
  EXPECT_FALSE(feedback[kWaist].stale);
  EXPECT_NEAR(feedback[kWaist].position_rad, 0.3, 1e-9);
  bus_.ClearFaults();
  feedback = Read();
  EXPECT_FALSE(feedback[kShoulder].stale);
  EXPECT_FALSE(feedback[kShoulder].faulted);
  EXPECT_EQ(feedback[kShoulder].consecutive_failures, 0u);
  EXPECT_EQ(feedback[kShoulder].timeouts, limit);
}

TEST_F(SimJointBusTest, CorruptRepliesAreCountedAtTheirProbability) {
  ASSERT_TRUE(PowerUp(bus_));
  bus_.SetJointFaults(Joint::kWristPitch, {.corrupt_reply_probability = 1.0});
  auto feedback = Read(BusStatus::kCorrupt);
  EXPECT_EQ(feedback[kWrist].last_status, BusStatus::kCorrupt);
  EXPECT_TRUE(feedback[kWrist].stale);
  EXPECT_EQ(feedback[kWrist].corrupt_replies, 1u);
  bus_.SetJointFaults(Joint::kWristPitch, {.corrupt_reply_probability = 0.3});
  for (int i = 0; i < 1000; ++i) bus_.ReadStates(&feedback);
  EXPECT_GT(feedback[kWrist].corrupt_replies, 1u + 240u);
  EXPECT_LT(feedback[kWrist].corrupt_replies, 1u + 360u);
  EXPECT_EQ(feedback[kWaist].corrupt_replies, 0u);
}

TEST_F(SimJointBusTest, InjectedErrorBitsAreReportedAsServoErrors) {
  ASSERT_TRUE(PowerUp(bus_));
  bus_.SetJointFaults(Joint::kWaist, {.overload = true});
  bus_.SetJointFaults(Joint::kElbow, {.overheat = true});
  const auto feedback = Read(BusStatus::kServoError);
  EXPECT_EQ(feedback[kWaist].error_bits, kErrorOverload);
  EXPECT_EQ(feedback[kElbow].error_bits, kErrorOverheating);
  EXPECT_EQ(feedback[kWaist].servo_errors, 1u);
  EXPECT_EQ(feedback[kShoulder].error_bits, 0);
  EXPECT_FALSE(feedback[kWaist].stale);
}

TEST_F(SimJointBusTest, SupplyVoltageSagsUnderLoad) {
  ASSERT_EQ(bus_.Configure(), BusStatus::kOk);
  const double idle_v = Read()[kWaist].voltage_v;
  EXPECT_NEAR(idle_v, 12.0, 0.1);
  ASSERT_EQ(bus_.SetTorque(true), BusStatus::kOk);
  for (std::size_t i = 0; i < kJointCount; ++i)
    bus_.SetJointFaults(static_cast<Joint>(i), {.stuck = true});
  ASSERT_EQ(bus_.WriteGoals(GoalsAt({0.5, 0.5, -0.5, 0.5})), BusStatus::kOk);
  bus_.Advance(0.1);
  const auto feedback = Read(BusStatus::kServoError);
  EXPECT_LT(feedback[kWaist].voltage_v, idle_v - 1.0);
  EXPECT_GT(feedback[kWaist].voltage_v, 9.0);
  EXPECT_NEAR(bus_.supply_voltage_v(), 12.0 - 0.25 * (3 * 1.4 + 1.5), 1e-9);
}

TEST_F(SimJointBusTest, SameSeedGivesTheSameRunAndAnotherSeedDiffers) {
  auto run = [this](std::uint64_t seed) {
    config::ServoBusConfig config = config_;
    config.mutable_sim()->set_seed(seed);
    SimJointBus bus(config, ArmGeometry{});
    EXPECT_TRUE(PowerUp(bus));
    bus.SetJointFaults(Joint::kElbow, {.corrupt_reply_probability = 0.5});
    std::vector<double> trace;
    JointFeedbacks feedback{};
    for (int i = 0; i < 50; ++i) {
      bus.Advance(0.01);
      bus.ReadStates(&feedback);
      trace.push_back(feedback[kWaist].voltage_v);
      trace.push_back(static_cast<double>(feedback[kElbow].corrupt_replies));
    }
    return trace;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(SimJointBusConfigTest, UnusableConfigurationIsRefusedNamingTheField) {
  config::ServoBusConfig config = DefaultBusConfig();
  config.mutable_elbow()->set_model("mx64");
  try {
    SimJointBus bus(config, ArmGeometry{});
    FAIL() << "an unknown model was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("servo_bus.elbow.model"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("mx28-p1, mx28-p2, ax12a"), std::string::npos);
  }
}

TEST(SimJointBusConfigTest, ConfiguredAngleLimitsNarrowTheGoalRange) {
  config::ServoBusConfig config = DefaultBusConfig();
  config.mutable_elbow()->set_min_position_ticks(1024);  // -90° with the zero at 2048
  config.mutable_elbow()->set_max_position_ticks(2048);
  SimJointBus bus(config, ArmGeometry{});
  ASSERT_TRUE(PowerUp(bus));
  EXPECT_NEAR(bus.travel(Joint::kElbow).min_rad, -kPi / 2, 1e-9);
  EXPECT_EQ(bus.WriteGoals(GoalsAt({0, 0, -1.6, 0})), BusStatus::kInvalidArgument);
  EXPECT_EQ(bus.WriteGoals(GoalsAt({0, 0, 0.01, 0})), BusStatus::kInvalidArgument);
  EXPECT_EQ(bus.WriteGoals(GoalsAt({0, 0, -1.5, 0})), BusStatus::kOk);
}

TEST(ArmGravityModelTest, ShoulderCarriesEveryMassAndTheWaistNone) {
  const ArmMasses masses{.upper_arm_kg = 1.0};
  const auto torque = GravityTorquesNm(ArmGeometry{}, masses, {0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(torque[1], 9.80665 * 1.0 * 0.100, 1e-9);
  EXPECT_DOUBLE_EQ(torque[0], 0.0);
  EXPECT_DOUBLE_EQ(torque[2], 0.0);
  const ArmMasses payload{.payload_kg = 1.0};
  const auto folded = GravityTorquesNm(ArmGeometry{}, payload, {0.0, kPi / 2, -kPi / 2, 0.0});
  EXPECT_NEAR(folded[1], 9.80665 * (0.179 + 0.140), 1e-9);  // upper arm vertical
  EXPECT_NEAR(folded[2], folded[1], 1e-9);
  EXPECT_NEAR(folded[3], 9.80665 * 0.140, 1e-9);
}

}  // namespace
}  // namespace handpick::hardware
