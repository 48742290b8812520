// The active self-check end to end: robot_server drives handpick-virtual-bus over a pty with the
// real serial driver, the virtual bus's servos carry the arm's gravity (--arm-gravity), and the
// check is asked for by an operator command while an operator stream (no hand) keeps the link
// up. A servo whose reading moves against its goal is caught by its reading; a shoulder whose
// `direction` is configured the wrong way round (its readings follow) by its gravity load.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "shared/dds/link_clock.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "tests/faults/fault_rig.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"

namespace handpick::fault_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using system_testing::RobotObserver;

// The station's stream without a hand, as when the operator watches the arm: keeps the link up.
class OperatorHeartbeat {
 public:
  OperatorHeartbeat(std::uint32_t domain, const std::string& robot_id)
      : participant_(dds::MakeParticipant(handpick::testing::LoopbackFlags(domain))),
        writer_(participant_),
        thread_([this, robot_id] { Run(robot_id); }) {}
  ~OperatorHeartbeat() {
    stop_ = true;
    thread_.join();
  }

 private:
  void Run(const std::string& robot_id) {
    const auto session = static_cast<std::uint64_t>(dds::WallClockMicros());
    for (std::uint64_t seq = 1; !stop_; ++seq) {
      auto pose = dds::MakeSample<handpick_TargetPose>(robot_id);
      pose.session_id = session;
      pose.seq = seq;
      pose.source_time_us = pose.capture_time_us = pose.send_time_us = dds::WallClockMicros();
      pose.capture_mono_us = pose.send_mono_us = dds::MonotonicMicros();
      pose.position_m = {0, 0.34, 0.09};
      pose.hand_present = false;
      writer_.Write(pose);
      std::this_thread::sleep_for(20ms);
    }
  }

  dds::Participant participant_;
  dds::Writer<handpick_TargetPose> writer_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class SelfCheckProcessTest : public ::testing::Test {
 protected:
  void StartRig(int test_case, const std::string& name, const std::string& shoulder) {
    domain_ = TestDomain(test_case);
    robot_id_ = "chk-" + name;
    const auto dir = system_testing::TestDirectory();
    const auto link = dir / (name + ".tty");
    bus_ = StartControlledBus(link, dir / (name + ".sock"), {"--arm-gravity"});
    control_ = std::make_unique<VirtualBusControl>(dir / (name + ".sock"), 10s);
    observer_ = std::make_unique<RobotObserver>(domain_);
    const std::string config = std::string(system_testing::kQuickRobotConfig) +
                               "servo_bus { reply_timeout_margin_us: 20000 " + shoulder + " }\n";
    const std::int64_t launched_us = dds::WallClockMicros();
    robot_ =
        system_testing::StartRobot(domain_, robot_id_,
                                   {"--hardware", "dynamixel:" + link.string(), "--config",
                                    system_testing::WriteTestFile(name + ".pbtxt", config).string(),
                                    "--state-dir", (dir / ("state-" + name)).string()});
    ASSERT_TRUE(Status([&](const auto& s) { return s.time_us >= launched_us; }, 30s))
        << "robot_server never published a status on the virtual bus";
    commands_ = std::make_unique<CommandSender>(domain_, robot_id_);
    ASSERT_TRUE(commands_->WaitForRobot(20s));
    heartbeat_ = std::make_unique<OperatorHeartbeat>(domain_, robot_id_);
    ASSERT_TRUE(Status([](const auto& s) { return s.operator_link == handpick_LINK_OK; }, 20s))
        << "the operator stream never reached the robot";
  }

  void TearDown() override {
    heartbeat_.reset();
    if (robot_) EXPECT_EQ(system_testing::Stop(*robot_, 15s), 0) << "robot_server did not stop";
    if (bus_) system_testing::Stop(*bus_, 5s);
  }

  std::optional<handpick_RobotStatus> Status(const RobotObserver::StatusTest& test,
                                             std::chrono::milliseconds timeout) {
    return observer_->WaitForStatus(robot_id_, test, timeout);
  }

  // Moves to the ready pose (shoulder, elbow and wrist loaded by gravity) and waits for rest.
  void Ready() {
    ASSERT_TRUE(commands_->Send(handpick_CMD_PICKING_READY_MODE));
    Status([](const auto& s) { return s.mode == handpick_MODE_PICKING_READY && s.arm_moving; },
           10s);
    ASSERT_TRUE(Status(
        [](const auto& s) { return s.mode == handpick_MODE_PICKING_READY && !s.arm_moving; }, 30s));
    std::this_thread::sleep_for(700ms);  // the servos finish the last ticks
  }

  // Runs the self-check, answering "yes" to each question it asks (as the person watching the
  // arm would); returns its summary fault ("self-check passed/FAILED ...").
  std::optional<handpick_Fault> SelfCheck() {
    since_us_ = dds::WallClockMicros();
    if (!commands_->Send(handpick_CMD_SELF_CHECK)) return std::nullopt;
    std::int64_t from_us = since_us_;
    for (int answers = 0; answers <= 4; ++answers) {
      const auto fault = observer_->WaitForFault(
          robot_id_, from_us,
          [](const handpick_Fault& f) {
            const std::string text(dds::TextOf(f.text));
            return text.starts_with("self-check passed") || text.starts_with("self-check FAILED") ||
                   text.find("command self-check refused") != std::string::npos ||
                   text.starts_with("self-check aborted") || text.starts_with("self-check: did");
          },
          60s);
      if (!fault || !std::string(dds::TextOf(fault->text)).starts_with("self-check: did")) {
        return fault;
      }
      questions_.emplace_back(dds::TextOf(fault->text));
      from_us = fault->time_us + 1;
      if (!commands_->Send(handpick_CMD_CONFIRM_YES)) return std::nullopt;
    }
    return std::nullopt;
  }

  // The line the check reported about `joint` ("self-check elbow: ...").
  std::string JointLine(const char* joint) {
    const std::string prefix = std::string("self-check ") + joint + ": ";
    const auto fault = observer_->WaitForFault(
        robot_id_, since_us_,
        [&](const handpick_Fault& f) {
          return std::string(dds::TextOf(f.text)).starts_with(prefix);
        },
        5s);
    return fault ? std::string(dds::TextOf(fault->text))
                 : "<no line about " + std::string(joint) + ">";
  }

  std::uint32_t domain_ = 0;
  std::string robot_id_;
  std::int64_t since_us_ = 0;
  std::vector<std::string> questions_;  // the check's y/n questions, in order
  std::unique_ptr<ChildProcess> bus_;
  std::unique_ptr<VirtualBusControl> control_;
  std::unique_ptr<RobotObserver> observer_;
  std::unique_ptr<ChildProcess> robot_;
  std::unique_ptr<CommandSender> commands_;
  std::unique_ptr<OperatorHeartbeat> heartbeat_;
};

TEST_F(SelfCheckProcessTest, AServoWhoseReadingMovesAgainstItsGoalIsCaught) {
  ASSERT_NO_FATAL_FAILURE(StartRig(40, "reversed", ""));
  ASSERT_NO_FATAL_FAILURE(Ready());
  EXPECT_EQ(control_->Command("reversed 3 on"), "ok\n");  // the elbow's feedback
  const auto summary = SelfCheck();
  ASSERT_TRUE(summary.has_value()) << "the self-check never reported";
  const std::string text(dds::TextOf(summary->text));
  std::cout << "[self-check] " << text << std::endl;
  EXPECT_EQ(summary->code, handpick_FAULT_SELF_CHECK_FAILED) << text;
  EXPECT_NE(text.find("elbow"), std::string::npos) << text;
  const std::string elbow = JointLine("elbow");
  std::cout << "[self-check] " << elbow << std::endl;
  EXPECT_NE(elbow.find("self-check elbow: reading moved opposite: -"), std::string::npos) << elbow;
  // The healthy shoulder passes, its load as gravity predicts: the model agrees with the arm.
  const std::string shoulder = JointLine("shoulder");
  std::cout << "[self-check] " << shoulder << std::endl;
  EXPECT_NE(shoulder.find("self-check shoulder: passed: +"), std::string::npos) << shoulder;
  EXPECT_EQ(shoulder.find("grav ~0"), std::string::npos) << "the load was not judged";
  // The waist, which gravity cannot judge, was asked about and confirmed.
  ASSERT_EQ(questions_.size(), 1u);
  EXPECT_EQ(
      questions_[0],
      "self-check: did the waist just turn counter-clockwise (seen from above)? answer y or n");
  EXPECT_NE(JointLine("waist").find("confirmed by eye"), std::string::npos);
}

TEST_F(SelfCheckProcessTest, AWrongShoulderDirectionIsCaughtByItsGravityLoad) {
  // Mirrored about straight up: the same reading there, so start-up looks fine.
  ASSERT_NO_FATAL_FAILURE(
      StartRig(41, "direction", "shoulder { direction: -1 zero_offset_ticks: 3072 }"));
  ASSERT_NO_FATAL_FAILURE(Ready());
  const auto summary = SelfCheck();
  ASSERT_TRUE(summary.has_value()) << "the self-check never reported";
  const std::string text(dds::TextOf(summary->text));
  std::cout << "[self-check] " << text << std::endl;
  EXPECT_EQ(summary->code, handpick_FAULT_SELF_CHECK_FAILED) << text;
  const std::string shoulder = JointLine("shoulder");
  std::cout << "[self-check] " << shoulder << std::endl;
  EXPECT_NE(shoulder.find("self-check shoulder: load vs gravity wrong: +"), std::string::npos)
      << "its readings follow, only the load tells: " << shoulder;
  EXPECT_NE(JointLine("elbow").find("passed"), std::string::npos);
}

TEST_F(SelfCheckProcessTest, AnEmergencyStopDuringTheCheckEndsItAndHoldsTheArm) {
  ASSERT_NO_FATAL_FAILURE(StartRig(42, "estop", ""));
  ASSERT_NO_FATAL_FAILURE(Ready());
  const std::int64_t asked_us = dds::WallClockMicros();
  ASSERT_TRUE(commands_->Send(handpick_CMD_SELF_CHECK));
  ASSERT_TRUE(Status([&](const auto& s) { return s.time_us > asked_us && s.arm_moving; }, 10s))
      << "the check never moved the arm";
  ASSERT_TRUE(commands_->Send(handpick_CMD_EMERGENCY_STOP));
  const auto aborted = observer_->WaitForFault(
      robot_id_, asked_us,
      [](const handpick_Fault& f) {
        return std::string(dds::TextOf(f.text)).starts_with("self-check aborted (emergency stop)");
      },
      10s);
  ASSERT_TRUE(aborted.has_value()) << "the check did not report its end";
  ASSERT_TRUE(Status(
      [](const auto& s) { return s.mode == handpick_MODE_EMERGENCY_STOP && !s.arm_moving; }, 5s));
  const std::int64_t still_from = dds::WallClockMicros();
  std::this_thread::sleep_for(1500ms);
  const auto held = observer_->JointStates(robot_id_, still_from);
  ASSERT_GE(held.size(), 10u);
  EXPECT_LT(MaxDifference(JointValues(held.front(), true), JointValues(held.back(), true)), 1e-6)
      << "the goals moved after the e-stop";
  const auto status = Status([](const auto&) { return true; }, 2s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->self_check[3].result, handpick_CHECK_FAILED) << "joint_motion";
}

}  // namespace
}  // namespace handpick::fault_testing
