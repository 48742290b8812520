#include "robot_server/hardware/joint_bus_factory.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "robot_server/hardware/sim/sim_joint_bus.h"
#include "tests/robot_server/hardware/sim_test_support.h"

namespace handpick::hardware {
namespace {

TEST(JointBusFactoryTest, SimBackendIsTheDefault) {
  const auto bus = MakeJointBus(testing::DefaultBusConfig());
  ASSERT_NE(bus, nullptr);
  EXPECT_EQ(bus->name(), "sim");
  EXPECT_EQ(bus->state(), BusState::kUnconfigured);
  EXPECT_EQ(bus->Configure(), BusStatus::kOk);
  EXPECT_EQ(bus->SetTorque(true), BusStatus::kOk);
}

TEST(JointBusFactoryTest, UnknownBackendNamesTheFieldAndTheAcceptedValues) {
  config::ServoBusConfig config = testing::DefaultBusConfig();
  config.set_backend("canbus");
  try {
    MakeJointBus(config);
    FAIL() << "an unknown backend was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("servo_bus.backend"), std::string::npos) << text;
    EXPECT_NE(text.find("canbus"), std::string::npos) << text;
    EXPECT_NE(text.find("\"sim\""), std::string::npos) << text;
  }
}

TEST(JointBusFactoryTest, ArmLinkLengthsReachTheGravityModel) {
  config::ServoBusConfig bus_config = testing::DefaultBusConfig();
  bus_config.mutable_sim()->set_clock("manual");
  config::ArmConfig arm = config::LoadRobotConfig(std::nullopt).arm();
  auto shoulder_load = [](std::unique_ptr<JointBusInterface> bus) {
    EXPECT_EQ(bus->Configure(), BusStatus::kOk);
    EXPECT_EQ(bus->SetTorque(true), BusStatus::kOk);
    JointFeedbacks feedback{};
    EXPECT_EQ(bus->ReadStates(&feedback), BusStatus::kOk);
    return feedback[static_cast<std::size_t>(Joint::kShoulder)].load;
  };
  const double seed_load = shoulder_load(MakeJointBus(bus_config, arm));
  EXPECT_NEAR(seed_load, shoulder_load(MakeJointBus(bus_config)), 1e-12)
      << "the default arm config and the seed's Table 1 should agree";
  arm.mutable_elbow()->set_a_m(0.25);
  EXPECT_GT(shoulder_load(MakeJointBus(bus_config, arm)), seed_load + 0.05);
}

}  // namespace
}  // namespace handpick::hardware
