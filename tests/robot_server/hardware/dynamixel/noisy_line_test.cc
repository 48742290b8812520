// The real serial driver bringing up the virtual servo bus over a pty on an imperfect line:
// 1 % and 3 % corrupted bytes (bring-up retries each exchange), servos that do not come up
// (each one named with its reason), and readings that passed the checksum but cannot be true
// (a one-off jump is discarded and counted, the last good reading kept).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>

#include "robot_server/hardware/dynamixel/dynamixel_joint_bus.h"
#include "robot_server/tools/virtual_bus/virtual_bus_server.h"
#include "tests/robot_server/hardware/dynamixel/bus_test_support.h"

namespace handpick::hardware::dynamixel {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// One MX-28 tick, rad.
constexpr double kMx28TickRad = 2 * M_PI / 4096;

class NoisyLine : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("dxl_noisy_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    VirtualBusOptions options;
    options.link_path = (dir_ / "tty").string();
    server_ = std::make_unique<VirtualBusServer>(options);
    server_->Start();
    config_ = testing::TestBusConfig(options.link_path);
    // A lost reply costs this much; the bring-up of a noisy line loses many.
    config_.set_reply_timeout_margin_us(20000);
  }
  void TearDown() override {
    bus_.reset();
    server_->Stop();
    std::filesystem::remove_all(dir_);
  }

  BusStatus BringUp() {
    bus_ = DynamixelJointBus::Create(config_);
    const BusStatus configured = bus_->Configure();
    return configured == BusStatus::kOk ? bus_->SetTorque(true) : configured;
  }

  // Every servo's goal equals where it stands: enabling torque moved nothing.
  void ExpectGoalsAtPositions() {
    server_->WithBus([](VirtualServoBus& bus) {
      for (VirtualServo& servo : bus.servos()) {
        EXPECT_EQ(servo.Get(Item::kGoalPosition),
                  static_cast<std::uint32_t>(std::lround(servo.position_ticks())))
            << "servo " << int(servo.id());
        EXPECT_EQ(servo.Get(Item::kTorqueEnable), 1u) << "servo " << int(servo.id());
      }
    });
  }

  JointFeedbacks Read() {
    JointFeedbacks feedback;
    bus_->ReadStates(&feedback);
    return feedback;
  }

  std::filesystem::path dir_;
  std::unique_ptr<VirtualBusServer> server_;
  config::ServoBusConfig config_;
  std::unique_ptr<DynamixelJointBus> bus_;
};

class CorruptedBringUp : public NoisyLine, public ::testing::WithParamInterface<double> {};

TEST_P(CorruptedBringUp, ComesUpEveryTimeWithItsGoalsWhereTheServosStand) {
  ASSERT_EQ(server_->Command("corrupt " + std::to_string(GetParam())), "ok");
  std::uint64_t retries = 0;
  constexpr int kBringUps = 4;
  for (int attempt = 0; attempt < kBringUps; ++attempt) {
    ASSERT_EQ(BringUp(), BusStatus::kOk)
        << "bring-up " << attempt << " failed: " << bus_->bring_up_failures();
    EXPECT_EQ(bus_->state(), BusState::kTorqueOn);
    EXPECT_TRUE(bus_->bring_up_failures().empty());
    // A read after the goals' SYNC WRITE (which has no reply) finds them applied.
    for (const JointFeedback& joint : Read()) {
      EXPECT_FALSE(joint.faulted) << "the bring-up's lost replies became a latched fault";
    }
    ExpectGoalsAtPositions();
    retries += bus_->bring_up_retries_used();
  }
  EXPECT_GT(retries, 0u) << "the line lost nothing: the test did not exercise the retries";
  ::testing::Test::RecordProperty("bring_up_retries", static_cast<int>(retries));
  std::printf("%.0f %% corrupted bytes: %d bring-ups, %llu retried exchanges\n", 100 * GetParam(),
              kBringUps, static_cast<unsigned long long>(retries));
}

INSTANTIATE_TEST_SUITE_P(Rates, CorruptedBringUp, ::testing::Values(0.01, 0.03),
                         [](const auto& info) {
                           return "percent_" + std::to_string(std::lround(100 * info.param));
                         });

TEST_F(NoisyLine, WithoutRetriesThreePercentCorruptionStopsTheBringUp) {
  // The control: the same line with retries off fails, so the test above measures them.
  config_.set_bring_up_retries(0);
  ASSERT_EQ(server_->Command("corrupt 0.03"), "ok");
  int failures = 0;
  for (int attempt = 0; attempt < 4; ++attempt) failures += BringUp() != BusStatus::kOk;
  EXPECT_GT(failures, 0);
}

TEST_F(NoisyLine, EveryServoThatDoesNotComeUpIsNamedWithItsReason) {
  ASSERT_EQ(server_->Command("silent 2 on"), "ok");
  ASSERT_EQ(server_->Command("silent 4 on"), "ok");
  config_.set_bring_up_retries(2);
  EXPECT_EQ(BringUp(), BusStatus::kNotFound);
  const std::string failures(bus_->bring_up_failures());
  EXPECT_THAT(failures, HasSubstr("shoulder (id 2): no servo answered"));
  EXPECT_THAT(failures, HasSubstr("wrist_pitch (id 4): no servo answered"));
  EXPECT_THAT(failures, HasSubstr("in 3 tries"));
  EXPECT_THAT(failures, Not(HasSubstr("waist")));
  EXPECT_THAT(failures, Not(HasSubstr("elbow")));
  EXPECT_EQ(bus_->state(), BusState::kUnconfigured);
  // Once they answer, the same bus comes up and forgets the old report.
  ASSERT_EQ(server_->Command("clear"), "ok");
  config_.set_bring_up_retries(8);  // a loaded machine loses a reply now and then
  EXPECT_EQ(BringUp(), BusStatus::kOk) << bus_->bring_up_failures();
  EXPECT_TRUE(bus_->bring_up_failures().empty());
}

TEST_F(NoisyLine, AReadingJumpThatPassedTheChecksumIsDiscardedAndCounted) {
  ASSERT_EQ(BringUp(), BusStatus::kOk);
  const JointFeedbacks before = Read();
  ASSERT_FALSE(before[1].stale);
  // 0.2 rad in one 1 ms cycle is 40 times the MX-28's no-load speed.
  ASSERT_EQ(server_->Command("jump 2 146"), "ok");
  const JointFeedbacks jumped = Read();
  EXPECT_TRUE(jumped[1].stale);
  EXPECT_EQ(jumped[1].last_status, BusStatus::kCorrupt);
  EXPECT_EQ(jumped[1].implausible_readings, 1u);
  EXPECT_EQ(jumped[1].corrupt_replies, 1u);
  EXPECT_DOUBLE_EQ(jumped[1].position_rad, before[1].position_rad) << "the last good one kept";
  const JointFeedbacks after = Read();
  EXPECT_FALSE(after[1].stale) << "the next true reading is accepted again";
  EXPECT_NEAR(after[1].position_rad, before[1].position_rad, kMx28TickRad);
  EXPECT_EQ(after[1].implausible_readings, 1u);
  for (std::size_t i : {0u, 2u, 3u}) EXPECT_EQ(after[i].implausible_readings, 0u);
}

TEST_F(NoisyLine, AMoveTheNextReadingConfirmsIsAccepted) {
  // Two readings that agree with each other are the arm, however far it went (pushed by hand
  // with torque off): the filter must not lock onto an old position.
  ASSERT_EQ(BringUp(), BusStatus::kOk);
  const JointFeedbacks before = Read();
  ASSERT_EQ(server_->Command("jump 3 300"), "ok");
  EXPECT_TRUE(Read()[2].stale);
  ASSERT_EQ(server_->Command("jump 3 300"), "ok");
  const JointFeedbacks confirmed = Read();
  EXPECT_FALSE(confirmed[2].stale);
  EXPECT_NEAR(std::abs(confirmed[2].position_rad - before[2].position_rad), 300 * kMx28TickRad,
              kMx28TickRad);
}

TEST_F(NoisyLine, AReversedReadingMovesAgainstTheGoal) {
  // The virtual bus's broken-feedback fault, which a position servo's own readings cannot
  // reveal except by moving: the reading goes the other way, at the servo's real speed, so the
  // plausibility check rightly lets it through.
  ASSERT_EQ(BringUp(), BusStatus::kOk);
  const JointFeedbacks before = Read();
  ASSERT_EQ(server_->Command("reversed 2 on"), "ok");
  JointGoals goals{};
  for (std::size_t i = 0; i < kJointCount; ++i) goals[i].position_rad = before[i].position_rad;
  goals[1] = {before[1].position_rad + 0.1, 0.5};
  ASSERT_EQ(bus_->WriteGoals(goals), BusStatus::kOk);
  JointFeedbacks after = before;
  const auto moved = [&] { return std::abs(after[1].position_rad - before[1].position_rad); };
  for (int cycle = 0; cycle < 100 && moved() < 0.1 - 2 * kMx28TickRad; ++cycle) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    after = Read();
  }
  EXPECT_NEAR(after[1].position_rad - before[1].position_rad, -0.1, 3 * kMx28TickRad);
  EXPECT_EQ(after[1].implausible_readings, 0u);
}

}  // namespace
}  // namespace handpick::hardware::dynamixel
