// The real serial driver (SerialPort + DynamixelJointBus) against the virtual servo bus over a
// pseudo-terminal: bring-up, motion, a mixed Protocol 1.0/2.0 chain, injected faults, and
// no heap allocation in the control cycle.
#include "robot_server/hardware/dynamixel/dynamixel_joint_bus.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <thread>

#include "robot_server/tools/virtual_bus/virtual_bus_server.h"
#include "tests/robot_server/hardware/dynamixel/bus_test_support.h"
#include "tests/support/allocation_counter.h"

namespace handpick::hardware::dynamixel {
namespace {

using namespace std::chrono_literals;

struct Chain {
  const char* name;
  const char* spec;
  const char* elbow_model;
};

class JointBusOverPty : public ::testing::TestWithParam<Chain> {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("dxl_bus_test_" + std::to_string(::getpid()) + "_" + GetParam().name);
    std::filesystem::create_directories(dir_);
    VirtualBusOptions options;
    options.link_path = (dir_ / "tty").string();
    options.servos = ParseServoSpec(GetParam().spec);
    server_ = std::make_unique<VirtualBusServer>(options);
    server_->Start();
    config_ = testing::TestBusConfig(options.link_path, GetParam().elbow_model);
  }
  void TearDown() override {
    bus_.reset();
    server_->Stop();
    std::filesystem::remove_all(dir_);
  }

  void BringUp() {
    bus_ = DynamixelJointBus::Create(config_);
    ASSERT_EQ(bus_->Configure(), BusStatus::kOk);
    ASSERT_EQ(bus_->SetTorque(true), BusStatus::kOk);
  }

  JointFeedbacks Read(BusStatus* status = nullptr) {
    JointFeedbacks feedback;
    const BusStatus result = bus_->ReadStates(&feedback);
    if (status != nullptr) *status = result;
    return feedback;
  }

  // The joint angle of servo `joint` at the centre of its travel under the test's config.
  double CentreAngleRad(std::size_t joint) const {
    const config::JointServoConfig* servos[] = {&config_.waist(), &config_.shoulder(),
                                                &config_.elbow(), &config_.wrist_pitch()};
    const config::JointServoConfig& servo = *servos[joint];
    const bool ax = servo.model() == "ax12a";
    const double centre_ticks = ax ? 512 : 2048;
    const double rad_per_tick = ax ? (300.0 / 1024.0) * M_PI / 180.0 : 2 * M_PI / 4096.0;
    return (centre_ticks - servo.zero_offset_ticks()) * rad_per_tick * servo.direction();
  }

  std::filesystem::path dir_;
  std::unique_ptr<VirtualBusServer> server_;
  config::ServoBusConfig config_;
  std::unique_ptr<DynamixelJointBus> bus_;
};

TEST_P(JointBusOverPty, ConfigureTorqueGoalsAndMotionIsObserved) {
  BringUp();
  EXPECT_EQ(bus_->state(), BusState::kTorqueOn);
  server_->WithBus([](VirtualServoBus& bus) {
    for (VirtualServo& servo : bus.servos()) EXPECT_EQ(servo.return_delay_us(), 20u);
  });
  BusStatus status;
  JointFeedbacks feedback = Read(&status);
  ASSERT_EQ(status, BusStatus::kOk);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    // Virtual servos start at their centre; the config's zero offset says what angle that is.
    EXPECT_NEAR(feedback[i].position_rad, CentreAngleRad(i), 1e-9) << JointName(Joint(i));
    EXPECT_NEAR(feedback[i].voltage_v, 12.0, 1e-9);
    EXPECT_FALSE(feedback[i].stale);
  }
  const JointGoals goals = {{{0.3, 2.0}, {0.2, 2.0}, {-0.25, 2.0}, {0.1, 2.0}}};
  ASSERT_EQ(bus_->WriteGoals(goals), BusStatus::kOk);
  const auto give_up = std::chrono::steady_clock::now() + 10s;
  bool arrived = false;
  bool saw_motion = false;
  while (!arrived && std::chrono::steady_clock::now() < give_up) {
    feedback = Read(&status);
    ASSERT_EQ(status, BusStatus::kOk);
    saw_motion = saw_motion || std::abs(feedback[0].velocity_rad_s) > 0.1;
    arrived = true;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      arrived = arrived && std::abs(feedback[i].position_rad - goals[i].position_rad) < 0.01;
    }
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_TRUE(arrived) << "joints did not reach their goals";
  EXPECT_TRUE(saw_motion) << "no joint speed was reported while moving";
  EXPECT_DOUBLE_EQ(feedback[2].goal_rad, -0.25);
  EXPECT_GT(std::abs(feedback[1].load), 0.0);
}

TEST_P(JointBusOverPty, SilentServoTimesOutIsStaleAndFaultsAfterTheLimit) {
  BringUp();
  const JointFeedbacks before = Read();
  EXPECT_EQ(server_->Command("silent 2 on"), "ok");
  BusStatus status;
  JointFeedbacks feedback;
  for (int i = 1; i <= 3; ++i) {
    feedback = Read(&status);
    EXPECT_EQ(status, BusStatus::kTimeout);
    EXPECT_EQ(feedback[1].consecutive_failures, static_cast<std::uint32_t>(i));
    EXPECT_EQ(feedback[1].faulted, i >= 3);
  }
  EXPECT_TRUE(feedback[1].stale);
  EXPECT_EQ(feedback[1].timeouts, 3u);
  EXPECT_EQ(feedback[1].last_status, BusStatus::kTimeout);
  EXPECT_DOUBLE_EQ(feedback[1].position_rad, before[1].position_rad);  // last good state kept
  for (std::size_t i : {0u, 2u, 3u}) {  // the servos behind it in the chain still answer
    EXPECT_FALSE(feedback[i].stale) << JointName(static_cast<Joint>(i));
    EXPECT_FALSE(feedback[i].faulted);
  }
  EXPECT_EQ(server_->Command("silent 2 off"), "ok");
  feedback = Read(&status);
  EXPECT_EQ(status, BusStatus::kOk);
  EXPECT_FALSE(feedback[1].stale);
  EXPECT_EQ(feedback[1].consecutive_failures, 0u);
  EXPECT_TRUE(feedback[1].faulted) << "a fault stays latched until the next Configure";
}

TEST_P(JointBusOverPty, CorruptedBytesAreCountedAndTheLastGoodStateKept) {
  BringUp();
  JointFeedbacks previous = Read();
  EXPECT_EQ(server_->Command("corrupt 0.02"), "ok");
  std::uint64_t failed_replies = 0, readings = 0, wrong_v1_readings = 0;
  for (int cycle = 0; cycle < 60; ++cycle) {
    const JointFeedbacks feedback = Read();
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (feedback[i].stale) {
        EXPECT_DOUBLE_EQ(feedback[i].position_rad, previous[i].position_rad);
        continue;
      }
      // The arm stands still, so any other position is corruption that passed as a reading.
      ++readings;
      const bool wrong = std::abs(feedback[i].position_rad - CentreAngleRad(i)) > 1e-9;
      const bool crc_protected = i == 2 && std::string(GetParam().elbow_model) == "mx28-p2";
      if (crc_protected) {
        EXPECT_FALSE(wrong) << "Protocol 2.0's CRC let a corrupted reply through";
      } else {
        wrong_v1_readings += wrong;
      }
    }
    previous = feedback;
  }
  for (const JointFeedback& joint : previous)
    failed_replies += joint.corrupt_replies + joint.timeouts;
  EXPECT_GT(failed_replies, 0u) << "2 % byte corruption over 60 cycles produced no failed reply";
  // Protocol 1.0's 8-bit sum misses pairs of flips that cancel; the plausibility check
  // catches most of the rest. What remains must stay rare.
  EXPECT_LE(wrong_v1_readings * 50, readings) << wrong_v1_readings << " of " << readings;
  ::testing::Test::RecordProperty("undetected_v1_readings", static_cast<int>(wrong_v1_readings));
  EXPECT_EQ(server_->Command("corrupt 0"), "ok");
  BusStatus status;
  Read(&status);
  EXPECT_EQ(status, BusStatus::kOk);
}

TEST_P(JointBusOverPty, OverloadBitIsReportedForThatJointOnly) {
  BringUp();
  EXPECT_EQ(server_->Command("fault 3 overload on"), "ok");
  BusStatus status;
  const JointFeedbacks feedback = Read(&status);
  EXPECT_EQ(status, BusStatus::kServoError);
  EXPECT_EQ(feedback[2].last_status, BusStatus::kServoError);
  EXPECT_TRUE(feedback[2].error_bits & kErrorOverload);
  EXPECT_EQ(feedback[2].servo_errors, 1u);
  EXPECT_FALSE(feedback[2].stale) << "a reply with error bits still carries valid data";
  for (std::size_t i : {0u, 1u, 3u}) {
    EXPECT_EQ(feedback[i].error_bits, 0);
  }
}

TEST_P(JointBusOverPty, WrongIdReplyIsCorrupt) {
  BringUp();
  EXPECT_EQ(server_->Command("wrongid 4 on"), "ok");
  BusStatus status;
  const JointFeedbacks feedback = Read(&status);
  EXPECT_EQ(status, BusStatus::kCorrupt);
  EXPECT_EQ(feedback[3].last_status, BusStatus::kCorrupt);
  EXPECT_EQ(feedback[3].corrupt_replies, 1u);
  EXPECT_TRUE(feedback[3].stale);
}

TEST_P(JointBusOverPty, BadGoalsAreRefusedBeforeAnythingIsSent) {
  BringUp();
  JointGoals goals{};
  goals[0].position_rad = std::nan("");
  EXPECT_EQ(bus_->WriteGoals(goals), BusStatus::kInvalidArgument);
  goals[0].position_rad = 0;
  goals[3].position_rad = 3.0;  // beyond the AX-12A's 300° range around its zero
  EXPECT_EQ(bus_->WriteGoals(goals), BusStatus::kInvalidArgument);
  goals[3].position_rad = 0;
  goals[1].speed_rad_s = -1;
  EXPECT_EQ(bus_->WriteGoals(goals), BusStatus::kInvalidArgument);
}

TEST_P(JointBusOverPty, ControlCycleDoesNotAllocate) {
  BringUp();
  JointGoals goals{};
  JointFeedbacks feedback;
  ASSERT_EQ(bus_->WriteGoals(goals), BusStatus::kOk);  // warm-up
  ASSERT_EQ(bus_->ReadStates(&feedback), BusStatus::kOk);
  const std::size_t before = handpick::testing::AllocationsOnThisThread();
  for (int cycle = 0; cycle < 100; ++cycle) {
    goals[0].position_rad = 0.001 * cycle;
    bus_->WriteGoals(goals);
    bus_->ReadStates(&feedback);
  }
  EXPECT_EQ(handpick::testing::AllocationsOnThisThread() - before, 0u);
}

TEST_P(JointBusOverPty, CloseSwitchesTorqueOff) {
  BringUp();
  bus_->Close();
  // SYNC WRITE has no reply: wait until the emulated servos have processed it.
  bool all_off = false;
  for (int attempt = 0; attempt < 200 && !all_off; ++attempt) {
    std::this_thread::sleep_for(5ms);
    server_->WithBus([&](VirtualServoBus& bus) {
      all_off = true;
      for (VirtualServo& servo : bus.servos())
        all_off = all_off && servo.Get(Item::kTorqueEnable) == 0;
    });
  }
  EXPECT_TRUE(all_off) << "a servo still has torque after Close()";
}

INSTANTIATE_TEST_SUITE_P(
    Chains, JointBusOverPty,
    ::testing::Values(Chain{"seed_arm", "1:mx28-p1,2:mx28-p1,3:mx28-p1,4:ax12a", "mx28-p1"},
                      Chain{"mixed", "1:mx28-p1,2:mx28-p1,3:mx28-p2,4:ax12a", "mx28-p2"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(JointBusConfigOverPty, ModelMismatchIsNotFound) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("dxl_mismatch_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  VirtualBusOptions options;
  options.link_path = (dir / "tty").string();
  VirtualBusServer server(options);
  server.Start();
  config::ServoBusConfig config = testing::TestBusConfig(options.link_path);
  config.mutable_waist()->set_model("ax12a");
  config.mutable_waist()->set_zero_offset_ticks(512);
  config.mutable_waist()->set_max_position_ticks(1023);
  auto bus = DynamixelJointBus::Create(config);
  EXPECT_EQ(bus->Configure(), BusStatus::kNotFound);
  EXPECT_EQ(bus->state(), BusState::kUnconfigured);
  server.Stop();
  std::filesystem::remove_all(dir);
}

TEST(JointBusConfigOverPty, EchoingAdapterWorksWithEchoDiscard) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("dxl_echo_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  VirtualBusOptions options;
  options.link_path = (dir / "tty").string();
  options.echo = true;
  VirtualBusServer server(options);
  server.Start();
  config::ServoBusConfig config = testing::TestBusConfig(options.link_path);
  config.set_discard_echo(true);
  auto bus = DynamixelJointBus::Create(config);
  EXPECT_EQ(bus->Configure(), BusStatus::kOk);
  JointFeedbacks feedback;
  EXPECT_EQ(bus->ReadStates(&feedback), BusStatus::kOk);
  bus.reset();
  server.Stop();
  std::filesystem::remove_all(dir);
}

TEST(ServoBusConfigCheck, EveryBadParameterIsReported) {
  config::ServoBusConfig config = testing::TestBusConfig("/dev/null");
  EXPECT_TRUE(CheckServoBusConfig(config).empty());
  config.mutable_waist()->set_model("mx64");
  config.mutable_shoulder()->set_id(3);  // same as the elbow
  config.mutable_elbow()->set_direction(0);
  config.mutable_wrist_pitch()->set_zero_offset_ticks(2048);  // beyond the AX-12A's 1023
  const auto issues = CheckServoBusConfig(config);
  std::vector<std::string> fields;
  for (const auto& issue : issues) fields.push_back(issue.field);
  EXPECT_THAT(fields, ::testing::UnorderedElementsAre("servo_bus.waist.model", "servo_bus.elbow.id",
                                                      "servo_bus.elbow.direction",
                                                      "servo_bus.wrist_pitch.zero_offset_ticks"));
  EXPECT_THROW(DynamixelJointBus::Create(config), config::ConfigError);
}

}  // namespace
}  // namespace handpick::hardware::dynamixel
