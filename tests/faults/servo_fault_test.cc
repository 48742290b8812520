// Servo faults injected into handpick-virtual-bus (its control socket) under a robot_server
// that drives it over the real serial driver: over-temperature and overload error bits, a servo
// that stops answering, a wrong-id reply, 1 % corrupted bytes. Each fault is detected, counted,
// reported naming the joint, and stops the arm (the configured safe stop); tolerated corruption
// alone never stops or misplaces a joint. Each case prints its detection time (injection → Fault
// sample). Timing bounds are generous safety limits for a loaded 2-core CI.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "tests/support/dds_test_env.h"
#include "tests/faults/fault_rig.h"
#include "tests/system/motion_checks.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"

namespace handpick::fault_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using system_testing::RobotObserver;

constexpr auto kRobotUp = 30s;
constexpr std::int64_t kMsUs = 1000;
// Goals of a held arm change by less than this (rad); any commanded motion is far larger.
constexpr double kHeldRad = 1e-6;
// One servo tick of the MX-28 (0.088°) and the AX-12A (0.29°), rad.
constexpr double kTickRad = 0.0052;
// Timeouts for an emulator that shares loaded CI cores: 20 ms more than the wire time before a
// reply counts as lost, still 5 lost replies in a row before the bus gives a joint up.
const std::string kBusConfig =
    std::string(system_testing::kQuickRobotConfig) +
    "servo_bus { reply_timeout_margin_us: 20000 max_consecutive_failures: 5 }\n";

// A servo reaches a goal within this after it was published (it moves at the goal stream's
// speed), and a joint may keep its last good reading up to max_feedback_gap_ms (200 ms).
constexpr std::int64_t kFollowWindowUs = 300'000;

// How far (rad) the worst goal of one mode move lies outside the segment from its first to its
// last goal: the limiter only ever moves a joint from where it was toward the mode's pose, so a
// corrupted position that reached the goals would leave the segment.
double WorstGoalOffSegment(const std::vector<handpick_JointState>& move) {
  if (move.empty()) return INFINITY;
  double worst = 0;
  for (int j = 0; j < system_testing::kJoints; ++j) {
    const double a = move.front().joints[j].goal_rad, b = move.back().joints[j].goal_rad;
    for (const handpick_JointState& state : move) {
      const double g = state.joints[j].goal_rad;
      worst = std::max({worst, std::min(a, b) - g, g - std::max(a, b)});
    }
  }
  return worst;
}

// How far (rad) the worst measured position lies outside the range of its joint's goals
// published in the `window_us` before it (and one cycle after): a servo is only ever between
// goals it was given, so a corrupted reading that reached the feedback lands outside.
double WorstOutsideGoalHull(const std::vector<handpick_JointState>& states,
                            std::int64_t window_us) {
  double worst = 0;
  for (const handpick_JointState& state : states) {
    for (int j = 0; j < system_testing::kJoints; ++j) {
      double low = INFINITY, high = -INFINITY;
      for (const handpick_JointState& earlier : states) {
        if (earlier.time_us < state.time_us - window_us ||
            earlier.time_us > state.time_us + 20'000) {
          continue;
        }
        low = std::min(low, earlier.joints[j].goal_rad);
        high = std::max(high, earlier.joints[j].goal_rad);
      }
      const double p = state.joints[j].position_rad;
      worst = std::max({worst, low - p, p - high});
    }
  }
  return worst;
}

struct ServoFaultCase {
  const char* command;  // virtual bus command
  handpick_FaultCode code;
  int joint;
  const char* joint_name;
};

class ServoFaultTest : public ::testing::Test {
 protected:
  void StartRig(int test_case, const std::string& name) {
    domain_ = TestDomain(test_case);
    robot_id_ = "flt-" + name;
    const auto dir = system_testing::TestDirectory();
    link_ = dir / (name + ".tty");
    bus_ = StartControlledBus(link_, dir / (name + ".sock"));
    control_ = std::make_unique<VirtualBusControl>(dir / (name + ".sock"), 10s);
    observer_ = std::make_unique<RobotObserver>(domain_);
    state_dir_ = dir / ("state-" + name);
    ASSERT_NO_FATAL_FAILURE(LaunchRobot());
    commands_ = std::make_unique<CommandSender>(domain_, robot_id_);
    ASSERT_TRUE(commands_->WaitForRobot(20s)) << "the robot's command reader never matched";
  }

  // Starts robot_server on the rig's bus and waits for its first status.
  void LaunchRobot() {
    const std::int64_t launched_us = dds::WallClockMicros();
    robot_ = system_testing::StartRobot(
        domain_, robot_id_,
        {"--hardware", "dynamixel:" + link_.string(), "--config",
         system_testing::WriteTestFile("servo-faults.pbtxt", kBusConfig).string(), "--state-dir",
         state_dir_.string()});
    ASSERT_TRUE(Status([&](const auto& s) { return s.time_us >= launched_us; }, kRobotUp))
        << "robot_server never published a status on the virtual bus";
  }

  void TearDown() override {
    if (robot_) {
      EXPECT_EQ(system_testing::Stop(*robot_, 15s), 0) << "robot_server did not stop";
    }
    if (bus_) system_testing::Stop(*bus_, 5s);
  }

  std::optional<handpick_RobotStatus> Status(const RobotObserver::StatusTest& test,
                                             std::chrono::milliseconds timeout) {
    return observer_->WaitForStatus(robot_id_, test, timeout);
  }

  // Sends `mode` and waits until the arm moves in it.
  void StartMoving(handpick_CommandKind command, handpick_RobotMode mode) {
    ASSERT_TRUE(commands_->Send(command));
    ASSERT_TRUE(Status([&](const auto& s) { return s.mode == mode && s.arm_moving; }, 20s))
        << "the arm never moved after command " << command;
  }

  // Sends `mode` and waits until the arm stands still in it.
  std::optional<handpick_RobotStatus> Settle(handpick_CommandKind command,
                                             handpick_RobotMode mode) {
    if (!commands_->Send(command)) return std::nullopt;
    Status([&](const auto& s) { return s.mode == mode && s.arm_moving; }, 10s);
    const auto settled =
        Status([&](const auto& s) { return s.mode == mode && !s.arm_moving; }, 30s);
    std::this_thread::sleep_for(500ms);  // the servos finish the last few ticks
    return settled;
  }

  std::int64_t Inject(const std::string& command) {
    const std::int64_t at = dds::WallClockMicros();
    EXPECT_EQ(control_->Command(command), "ok\n") << command;
    return at;
  }

  std::vector<double> BusTruth(bool goals) {
    return TicksToJointRad(ParseBusStatus(control_->Command("status")), goals);
  }

  void ExpectFaultStopsTheArm(const ServoFaultCase& c, const char* label);

  std::uint32_t domain_ = 0;
  std::string robot_id_;
  std::filesystem::path link_;
  std::filesystem::path state_dir_;
  std::unique_ptr<ChildProcess> bus_;
  std::unique_ptr<VirtualBusControl> control_;
  std::unique_ptr<RobotObserver> observer_;
  std::unique_ptr<ChildProcess> robot_;
  std::unique_ptr<CommandSender> commands_;
};

void ServoFaultTest::ExpectFaultStopsTheArm(const ServoFaultCase& c, const char* label) {
  // The arm swings toward the basket; the fault comes mid-motion.
  ASSERT_NO_FATAL_FAILURE(StartMoving(handpick_CMD_DROP_MODE, handpick_MODE_DROP));
  const std::int64_t injected = Inject(c.command);
  const auto fault = observer_->WaitForFault(
      robot_id_, injected,
      [&](const handpick_Fault& f) {
        return f.code == c.code && f.severity == handpick_SEVERITY_CRITICAL;
      },
      10s);
  ASSERT_TRUE(fault.has_value()) << "no fault " << c.code << " after \"" << c.command << "\"";
  const std::string text(dds::TextOf(fault->text));
  EXPECT_EQ(fault->joint_index, c.joint) << text;
  EXPECT_NE(text.find(c.joint_name), std::string::npos) << text;
  EXPECT_EQ(fault->severity, handpick_SEVERITY_CRITICAL) << text;
  const double detection_ms = static_cast<double>(fault->time_us - injected) / kMsUs;
  EXPECT_LT(detection_ms, 5000) << text;
  std::cout << "[figure] " << label << " on " << c.joint_name << ": detected in " << detection_ms
            << " ms: " << text << std::endl;
  RecordProperty("detection_ms", std::to_string(detection_ms));

  // The configured reaction: safe stop with the fault latched, and the arm held.
  const auto stopped = Status(
      [](const auto& s) { return s.mode == handpick_MODE_SAFE_STOP && s.fault_latched; }, 5s);
  ASSERT_TRUE(stopped.has_value()) << "the arm did not go to safe stop";
  ASSERT_TRUE(Status([](const auto& s) { return !s.arm_moving; }, 5s)) << "the arm kept moving";
  const std::int64_t still_from = dds::WallClockMicros();
  std::this_thread::sleep_for(1500ms);
  const auto held = observer_->JointStates(robot_id_, still_from);
  ASSERT_GE(held.size(), 10u);
  EXPECT_LT(MaxDifference(JointValues(held.front(), true), JointValues(held.back(), true)),
            kHeldRad)
      << "the goals moved in safe stop";
  // Refused while latched: the arm does not resume the swing.
  ASSERT_TRUE(commands_->Send(handpick_CMD_DROP_MODE));
  EXPECT_TRUE(observer_->WaitForFault(
      robot_id_, still_from,
      [](const handpick_Fault& f) { return f.code == handpick_FAULT_COMMAND_REFUSED; }, 5s))
      << "a mode command was not refused in safe stop";
}

TEST_F(ServoFaultTest, OverTemperatureStopsTheArmNamingTheJoint) {
  ASSERT_NO_FATAL_FAILURE(StartRig(0, "hot"));
  ExpectFaultStopsTheArm({"fault 3 overheat on", handpick_FAULT_SERVO_OVER_TEMPERATURE, 2, "elbow"},
                         "over-temperature");
  const auto status = observer_->LatestStatus(robot_id_);
  ASSERT_TRUE(status.has_value());
  EXPECT_GT(status->servo_error_replies, 0u) << "replies with error bits were not counted";
}

TEST_F(ServoFaultTest, OverloadStopsTheArmNamingTheJoint) {
  ASSERT_NO_FATAL_FAILURE(StartRig(1, "load"));
  ExpectFaultStopsTheArm({"fault 2 overload on", handpick_FAULT_SERVO_OVERLOAD, 1, "shoulder"},
                         "overload");
  const auto status = observer_->LatestStatus(robot_id_);
  ASSERT_TRUE(status.has_value());
  EXPECT_GT(status->servo_error_replies, 0u);
}

TEST_F(ServoFaultTest, ASilentServoStopsTheArmNamingTheJoint) {
  ASSERT_NO_FATAL_FAILURE(StartRig(2, "silent"));
  ExpectFaultStopsTheArm({"silent 4 on", handpick_FAULT_SERVO_TIMEOUT, 3, "wrist_pitch"},
                         "silent servo");
  const auto status = Status([](const auto& s) { return s.servo_timeouts >= 5; }, 5s);
  EXPECT_TRUE(status.has_value()) << "the lost replies were not counted";
}

TEST_F(ServoFaultTest, AWrongIdReplyStopsTheArmNamingTheJoint) {
  ASSERT_NO_FATAL_FAILURE(StartRig(3, "wrongid"));
  ExpectFaultStopsTheArm({"wrongid 1 on", handpick_FAULT_SERVO_CORRUPT, 0, "waist"},
                         "wrong-id reply");
  const auto status = Status([](const auto& s) { return s.servo_corrupt_replies >= 5; }, 5s);
  EXPECT_TRUE(status.has_value()) << "the wrong-id replies were not counted";
}

// 1 % of the reply bytes corrupted: the same moves end at the same goals and positions as
// without corruption (the bus's own positions are the reference), no goal leaves its move's
// path, nothing latches, and the corrupt replies are counted and reported as warnings naming
// joints.
TEST_F(ServoFaultTest, OnePercentCorruptionNeverMovesAJointToAWrongPosition) {
  ASSERT_NO_FATAL_FAILURE(StartRig(4, "corrupt"));
  const std::int64_t reference_from = dds::WallClockMicros();
  ASSERT_TRUE(Settle(handpick_CMD_DROP_MODE, handpick_MODE_DROP));
  const std::vector<double> reference_drop = BusTruth(false);
  const double reference_off_segment =
      WorstGoalOffSegment(observer_->JointStates(robot_id_, reference_from));
  ASSERT_TRUE(Settle(handpick_CMD_PICKING_READY_MODE, handpick_MODE_PICKING_READY));
  const std::vector<double> reference_ready = BusTruth(false);
  ASSERT_EQ(reference_ready.size(), 4u);

  const std::int64_t corrupt_from = Inject("corrupt 0.01");
  const auto dropped = Settle(handpick_CMD_DROP_MODE, handpick_MODE_DROP);
  ASSERT_TRUE(dropped.has_value()) << "the arm did not reach the basket under corruption";
  const std::int64_t dropped_us = dds::WallClockMicros();
  EXPECT_LT(MaxDifference(BusTruth(false), reference_drop), 2 * kTickRad);
  EXPECT_LT(MaxDifference(BusTruth(true), reference_drop), 2 * kTickRad);
  const auto ready = Settle(handpick_CMD_PICKING_READY_MODE, handpick_MODE_PICKING_READY);
  ASSERT_TRUE(ready.has_value());
  EXPECT_LT(MaxDifference(BusTruth(false), reference_ready), 2 * kTickRad);
  const std::int64_t corrupt_to = dds::WallClockMicros();

  const auto states = observer_->JointStates(robot_id_, corrupt_from, corrupt_to);
  ASSERT_GE(states.size(), 50u);
  const double off_segment =
      std::max(WorstGoalOffSegment(observer_->JointStates(robot_id_, corrupt_from, dropped_us)),
               WorstGoalOffSegment(observer_->JointStates(robot_id_, dropped_us, corrupt_to)));
  EXPECT_LT(off_segment, kTickRad) << "a goal left the straight path of its move (without "
                                      "corruption: "
                                   << reference_off_segment << " rad)";
  // Reported, not asserted: Protocol 1.0's checksum misses pairs of flips that cancel, so a
  // measured value can be wrong for a sample; the goals above show it never moved the arm.
  const double outside = WorstOutsideGoalHull(states, kFollowWindowUs);
  for (const handpick_RobotStatus& s : observer_->Statuses(robot_id_)) {
    if (s.time_us < corrupt_from) continue;
    EXPECT_FALSE(s.fault_latched) << "corruption alone latched a fault (status " << s.seq << ")";
    EXPECT_NE(s.mode, handpick_MODE_SAFE_STOP);
  }
  int warnings = 0;
  for (const handpick_Fault& f : observer_->Faults(robot_id_, corrupt_from)) {
    EXPECT_NE(f.severity, handpick_SEVERITY_CRITICAL) << dds::TextOf(f.text);
    if (f.code != handpick_FAULT_SERVO_CORRUPT) continue;
    ++warnings;
    EXPECT_GE(f.joint_index, 0);
    EXPECT_NE(std::string(dds::TextOf(f.text)).find("tolerated"), std::string::npos);
  }
  EXPECT_GT(warnings, 0) << "tolerated corruption was never reported";
  const auto counted = observer_->LatestStatus(robot_id_);
  ASSERT_TRUE(counted.has_value());
  EXPECT_GT(counted->servo_corrupt_replies, 0u) << "the corrupt replies were not counted";
  std::cout << "[figure] 1% corruption: " << counted->servo_corrupt_replies << " corrupt, "
            << counted->servo_timeouts << " lost replies over "
            << (corrupt_to - corrupt_from) / 1000 << " ms, " << warnings
            << " warnings, goals off their path " << off_segment
            << " rad, worst measured sample outside the goals " << outside << " rad, no latch"
            << std::endl;
}

// A restart on a noisy line (it could not come up at 1 % before): the bring-up retries each
// exchange, every joint's start comes from two agreeing readings of its own, and the first
// goals are where the servos stand, with nothing latched.
TEST_F(ServoFaultTest, ARestartComesUpOnALineWithOneOrThreePercentCorruptedBytes) {
  ASSERT_NO_FATAL_FAILURE(StartRig(5, "noisy-restart"));
  ASSERT_TRUE(Settle(handpick_CMD_DROP_MODE, handpick_MODE_DROP)) << "away from the centres";
  for (const char* rate : {"0.01", "0.03"}) {
    ASSERT_EQ(system_testing::Stop(*robot_, 15s), 0) << "robot_server did not stop";
    robot_.reset();
    const std::vector<double> servos = BusTruth(false);
    Inject(std::string("corrupt ") + rate);
    const std::int64_t restart_us = dds::WallClockMicros();
    ASSERT_NO_FATAL_FAILURE(LaunchRobot()) << "no restart at corruption " << rate;
    ASSERT_TRUE(observer_->WaitForJointStates(robot_id_, restart_us, 1, 10s));
    const auto after = observer_->JointStates(robot_id_, restart_us);
    ASSERT_FALSE(after.empty());
    const double jump = MaxDifference(JointValues(after.front(), true), servos);
    EXPECT_LT(jump, 2 * kTickRad) << "the first goals are not where the servos stand";
    const auto status = observer_->LatestStatus(robot_id_);
    ASSERT_TRUE(status.has_value());
    EXPECT_FALSE(status->fault_latched) << "corruption during the bring-up latched a fault";
    std::cout << "[figure] restart at corruption " << rate << ": first joint state "
              << (after.front().time_us - restart_us) / 1000 << " ms after launch, goals " << jump
              << " rad from the servos" << std::endl;
    Inject("corrupt 0");
  }
}

}  // namespace
}  // namespace handpick::fault_testing
