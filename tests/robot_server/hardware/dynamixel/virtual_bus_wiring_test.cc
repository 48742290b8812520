// The virtual bus's wiring and hands, which handpick-dxl's setup and calibrate tests rely on:
// servos that start unplugged or at their own rate, "plug" and "move" commands, and servos that
// hear only their own line rate when the host's rate is known; and servos that carry the arm's
// gravity (--arm-gravity), which the self-check's load test relies on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/tools/virtual_bus/fault_commands.h"
#include "robot_server/tools/virtual_bus/virtual_servo_bus.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware::dynamixel {
namespace {

using ::testing::HasSubstr;

std::size_t PingReplies(VirtualServoBus& bus, std::uint8_t id) {
  ReplyPlan plan;
  bus.Handle(MakePing(Protocol::kV1, id), &plan);
  return plan.count;
}

TEST(VirtualBusSpecTest, RatesAndUnpluggedServosParse) {
  const auto servos =
      ParseServoSpec("1:mx28-p1:57600,1:mx28-p1:unplugged,1:ax12a:1000000:unplugged");
  ASSERT_EQ(servos.size(), 3u);
  EXPECT_EQ(servos[0].baud, 57600u);
  EXPECT_FALSE(servos[0].unplugged);
  EXPECT_TRUE(servos[1].unplugged);
  EXPECT_TRUE(servos[2].unplugged);
  EXPECT_EQ(servos[2].baud, 1000000u);
  for (const char* bad : {"1:mx28-p1,1:mx28-p1", "1:mx28-p1:5000000", "1:mx28-p1:fast",
                          "1:mx28-p1:57600:unplugged:x", "1"}) {
    EXPECT_THROW(ParseServoSpec(bad), std::invalid_argument) << bad;
  }
  // One id at two rates is two servos a scan finds apart.
  EXPECT_EQ(ParseServoSpec("3:mx28-p2,3:mx28-p2:57600").size(), 2u);
}

TEST(VirtualBusWiringTest, UnpluggedServosHearNothingUntilPlugged) {
  VirtualServoBus bus(ParseServoSpec("1:mx28-p1,1:mx28-p1:unplugged"));
  EXPECT_EQ(PingReplies(bus, 1), 1u);  // only the plugged one
  EXPECT_THAT(ApplyFaultCommand(bus, "plug 2 on"), HasSubstr("a plugged servo already uses"));
  EXPECT_EQ(ApplyFaultCommand(bus, "plug 1 off"), "ok");
  EXPECT_EQ(ApplyFaultCommand(bus, "plug 2 on"), "ok");
  EXPECT_EQ(PingReplies(bus, 1), 1u);
  EXPECT_EQ(ApplyFaultCommand(bus, "clear"), "ok");  // wiring is not a fault
  EXPECT_EQ(PingReplies(bus, 1), 1u);
  EXPECT_THAT(ApplyFaultCommand(bus, "plug 3 on"), HasSubstr("1 … 2"));
  EXPECT_THAT(ApplyFaultCommand(bus, "status"), HasSubstr("plugged false"));
}

TEST(VirtualBusWiringTest, ServosHearOnlyTheirOwnRateWhenTheLineRateIsKnown) {
  VirtualServoBus bus(ParseServoSpec("1:mx28-p1,2:mx28-p1:57600"), 1, 1000000);
  bus.set_line_baud(1000000);
  EXPECT_EQ(PingReplies(bus, 1), 1u);
  EXPECT_EQ(PingReplies(bus, 2), 0u);
  bus.set_line_baud(57600);
  EXPECT_EQ(PingReplies(bus, 1), 0u);
  EXPECT_EQ(PingReplies(bus, 2), 1u);  // its code 34 is 57 142 bit/s, within 3 %
  bus.set_line_baud(0);                // unknown rate: every servo hears
  EXPECT_EQ(PingReplies(bus, 1) + PingReplies(bus, 2), 2u);
}

TEST(VirtualBusWiringTest, AHandMovesAServoOnlyWithTorqueOff) {
  VirtualServoBus bus(ParseServoSpec("1:mx28-p1"));
  EXPECT_EQ(ApplyFaultCommand(bus, "move 1 3000"), "ok");
  EXPECT_EQ(bus.Find(1)->Get(Item::kPresentPosition), 3000u);
  bus.Find(1)->Set(Item::kTorqueEnable, 1);
  EXPECT_THAT(ApplyFaultCommand(bus, "move 1 100"), HasSubstr("torque on"));
  EXPECT_EQ(bus.Find(1)->Get(Item::kPresentPosition), 3000u);
  EXPECT_THAT(ApplyFaultCommand(bus, "move 1 -5"), HasSubstr("move ID TICKS"));
  EXPECT_THAT(ApplyFaultCommand(bus, "move 9 5"), HasSubstr("no servo with id 9"));
}

// The load a servo of the chain reports, as a fraction of its stall torque (its own sense).
double ReportedLoad(VirtualServoBus& bus, std::uint8_t id) {
  VirtualServo* servo = bus.Find(id);
  return LoadRawToFraction(servo->model(), servo->Get(Item::kPresentLoad));
}

TEST(VirtualBusArmGravityTest, EachServoReportsItsJointsGravityLoadByTheArmModel) {
  const config::RobotConfig arm = config::LoadRobotConfig(std::nullopt);
  const GravityLoadModel gravity(arm.servo_bus(), GeometryOf(arm.arm()));
  VirtualServoBus bus(DefaultChain());
  bus.CarryArm(arm.servo_bus(), GeometryOf(arm.arm()));
  for (std::uint8_t id = 1; id <= 4; ++id) bus.Find(id)->Set(Item::kTorqueEnable, 1);
  // Shoulder 60° (1024 + 60° of ticks), elbow -90°, the others at their zero.
  const double tick = bus.Find(2)->model().radians_per_tick();
  bus.Find(2)->Set(Item::kGoalPosition,
                   1024 + static_cast<std::uint32_t>(std::lround(M_PI / 3 / tick)));
  bus.Find(3)->Set(Item::kGoalPosition,
                   2048 - static_cast<std::uint32_t>(std::lround(M_PI / 2 / tick)));
  for (int i = 0; i < 400; ++i) bus.Advance(0.01);  // there, and at rest
  const auto expected = gravity.Loads({0, M_PI / 3, -M_PI / 2, 0});
  EXPECT_NEAR(ReportedLoad(bus, 1), 0, 0.002) << "the waist carries none";
  for (std::uint8_t id = 2; id <= 4; ++id) {
    EXPECT_GT(std::abs(expected[id - 1]), 0.05) << "a pose where gravity loads joint " << int{id};
    EXPECT_NEAR(ReportedLoad(bus, id), expected[id - 1], 0.005) << "servo " << int{id};
  }
}

TEST(VirtualBusArmGravityTest, AServoMountedMirroredReportsTheLoadInItsOwnSense) {
  config::RobotConfig arm = config::LoadRobotConfig(std::nullopt);
  VirtualServoBus plain(DefaultChain());
  plain.CarryArm(arm.servo_bus(), GeometryOf(arm.arm()));
  arm.mutable_servo_bus()->mutable_elbow()->set_direction(-1);
  VirtualServoBus mirrored(DefaultChain());
  mirrored.CarryArm(arm.servo_bus(), GeometryOf(arm.arm()));
  for (VirtualServoBus* bus : {&plain, &mirrored}) {
    for (std::uint8_t id = 1; id <= 4; ++id) bus->Find(id)->Set(Item::kTorqueEnable, 1);
    bus->Find(2)->Set(Item::kGoalPosition, 1300);  // shoulder below straight up: loads the elbow
    for (int i = 0; i < 400; ++i) bus->Advance(0.01);
  }
  EXPECT_GT(std::abs(ReportedLoad(plain, 3)), 0.05);
  EXPECT_NEAR(ReportedLoad(mirrored, 3), -ReportedLoad(plain, 3), 0.005);
}

}  // namespace
}  // namespace handpick::hardware::dynamixel
