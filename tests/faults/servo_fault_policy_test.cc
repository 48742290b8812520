// How servo faults are judged: corrupted replies tolerated (counted and reported, the last good
// reading kept) until a joint goes too long without a good reply; timeouts and error bits stop
// the arm; one corrupted reading can never become the start-up position; an interrupted pick
// holds the arm in safe stop until a fault reset.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "robot_server/core/feedback_monitor.h"
#include "robot_server/core/motion_limiter.h"
#include "robot_server/core/robot_controller.h"
#include "robot_server/server/startup_position.h"
#include "shared/config/config_loader.h"

namespace handpick::robot {
namespace {

using ::testing::_;
using ::testing::DoAll;
using ::testing::Return;
using ::testing::SetArgPointee;

constexpr std::int64_t kCycleUs = 10'000;
constexpr int kElbow = 2;

config::SafetyConfig Safety(bool tolerate) {
  config::SafetyConfig safety = config::LoadRobotConfig(std::nullopt).safety();
  safety.set_tolerate_corrupt_replies(tolerate);
  safety.set_max_feedback_gap_ms(100);
  safety.set_corrupt_report_interval_ms(1000);
  return safety;
}

hardware::JointFeedbacks Healthy() {
  hardware::JointFeedbacks feedback{};
  for (auto& joint : feedback) {
    joint.temperature_c = 35;
    joint.voltage_v = 12;
  }
  return feedback;
}

// One failed read of `joint` as the bus reports it (stale, counted, faulted at the limit 5).
void FailRead(hardware::JointFeedback* joint, hardware::BusStatus status) {
  joint->stale = true;
  joint->last_status = status;
  ++joint->consecutive_failures;
  joint->faulted = joint->consecutive_failures >= 5;
  if (status == hardware::BusStatus::kCorrupt) ++joint->corrupt_replies;
  if (status == hardware::BusStatus::kTimeout) ++joint->timeouts;
}

void GoodRead(hardware::JointFeedback* joint) {
  joint->stale = false;
  joint->faulted = false;
  joint->consecutive_failures = 0;
  joint->last_status = hardware::BusStatus::kOk;
}

class FeedbackMonitorTest : public ::testing::Test {
 protected:
  // Checks one cycle; the verdicts raised.
  std::vector<FeedbackVerdict> Cycle(FeedbackMonitor& monitor) {
    now_ += kCycleUs;
    FeedbackMonitor::Verdicts verdicts;
    const int count = monitor.Check(feedback_, now_, &verdicts);
    return {verdicts.begin(), verdicts.begin() + count};
  }
  static int Stops(const std::vector<FeedbackVerdict>& verdicts) {
    int stops = 0;
    for (const auto& v : verdicts) stops += v.stop;
    return stops;
  }

  hardware::JointFeedbacks feedback_ = Healthy();
  std::int64_t now_ = 1'000'000;
};

TEST_F(FeedbackMonitorTest, ToleratedCorruptionIsReportedWithItsCountButNeverStops) {
  FeedbackMonitor monitor(Safety(true));
  Cycle(monitor);
  int warnings = 0, stops = 0;
  // Bursts of up to 7 corrupt replies (70 ms, under the 100 ms gap) between good ones, 3 s long.
  for (int burst = 0; burst < 40; ++burst) {
    for (int i = 0; i < 7; ++i) {
      FailRead(&feedback_[kElbow], hardware::BusStatus::kCorrupt);
      const auto verdicts = Cycle(monitor);
      stops += Stops(verdicts);
      for (const auto& v : verdicts) {
        if (v.stop) continue;
        ++warnings;
        EXPECT_EQ(v.code, FaultCode::kServoCorrupt);
        EXPECT_EQ(v.joint, kElbow);
        EXPECT_GT(v.value, 0);
      }
    }
    GoodRead(&feedback_[kElbow]);
    Cycle(monitor);
  }
  EXPECT_EQ(stops, 0) << "corruption alone stopped the arm although the config tolerates it";
  // Reported at once, then at most once per second: 3.2 s of bursts → 3 or 4 warnings.
  EXPECT_GE(warnings, 3);
  EXPECT_LE(warnings, 4);
}

TEST_F(FeedbackMonitorTest, AJointWithoutAGoodReplyPastTheGapStopsTheArmByName) {
  FeedbackMonitor monitor(Safety(true));
  Cycle(monitor);
  std::vector<FeedbackVerdict> stops;
  int cycles = 0;
  while (stops.empty() && cycles < 100) {
    FailRead(&feedback_[kElbow], hardware::BusStatus::kCorrupt);  // e.g. a wrong-id servo
    for (const auto& v : Cycle(monitor)) {
      if (v.stop) stops.push_back(v);
    }
    ++cycles;
  }
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0].code, FaultCode::kServoCorrupt);
  EXPECT_EQ(stops[0].joint, kElbow);
  EXPECT_EQ(cycles, 10) << "the 100 ms gap is 10 cycles of 10 ms";
  EXPECT_GE(stops[0].value, 100.0);
}

TEST_F(FeedbackMonitorTest, WithoutToleranceTheBusLimitOfCorruptRepliesStops) {
  FeedbackMonitor monitor(Safety(false));
  Cycle(monitor);
  int cycles = 0, stops = 0;
  while (stops == 0 && cycles < 100) {
    FailRead(&feedback_[kElbow], hardware::BusStatus::kCorrupt);
    stops = Stops(Cycle(monitor));
    ++cycles;
  }
  EXPECT_EQ(cycles, 5) << "the bus faults the joint after 5 failed reads";
}

TEST_F(FeedbackMonitorTest, ASilentServoStopsAtTheBusLimitEvenWithTolerance) {
  FeedbackMonitor monitor(Safety(true));
  Cycle(monitor);
  std::vector<FeedbackVerdict> verdicts;
  int cycles = 0;
  while (verdicts.empty() && cycles < 100) {
    FailRead(&feedback_[3], hardware::BusStatus::kTimeout);
    verdicts = Cycle(monitor);
    ++cycles;
  }
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_EQ(verdicts[0].code, FaultCode::kServoTimeout);
  EXPECT_EQ(verdicts[0].joint, 3);
  EXPECT_TRUE(verdicts[0].stop);
  EXPECT_EQ(cycles, 5);
}

TEST_F(FeedbackMonitorTest, ErrorBitsStopAtTheFirstReplyThatCarriesThem) {
  FeedbackMonitor monitor(Safety(true));
  Cycle(monitor);
  feedback_[1].error_bits = hardware::kErrorOverload;
  auto verdicts = Cycle(monitor);
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_EQ(verdicts[0].code, FaultCode::kServoOverload);
  EXPECT_EQ(verdicts[0].joint, 1);
  feedback_[1].error_bits = hardware::kErrorOverheating;
  verdicts = Cycle(monitor);
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_EQ(verdicts[0].code, FaultCode::kServoOverheat);
}

// A bus whose reads come from a script, for the start-up position.
class ScriptedBus : public hardware::JointBusInterface {
 public:
  MOCK_METHOD(hardware::BusStatus, Configure, (), (override));
  MOCK_METHOD(hardware::BusStatus, SetTorque, (bool), (override));
  MOCK_METHOD(hardware::BusStatus, WriteGoals, (const hardware::JointGoals&), (override));
  MOCK_METHOD(hardware::BusStatus, ReadStates, (hardware::JointFeedbacks*), (override));
  MOCK_METHOD(void, Close, (), (override));
  hardware::BusState state() const override { return hardware::BusState::kConfigured; }
  std::string_view name() const override { return "scripted"; }
};

hardware::JointFeedbacks At(double waist, double shoulder, double elbow, double wrist) {
  hardware::JointFeedbacks feedback = Healthy();
  const double joints[] = {waist, shoulder, elbow, wrist};
  for (int j = 0; j < 4; ++j) feedback[j].position_rad = joints[j];
  return feedback;
}

TEST(StartupPosition, ACorruptedReadThatPassedTheChecksumNeverBecomesTheStart) {
  ScriptedBus bus;
  const auto truth = At(0.5, 1.2, -0.4, 0.1);
  const auto corrupted = At(0.5, 1.2, -0.4 + 0.75, 0.1);  // a flipped high bit of the elbow
  EXPECT_CALL(bus, ReadStates(_))
      .WillOnce(DoAll(SetArgPointee<0>(truth), Return(hardware::BusStatus::kOk)))
      .WillOnce(DoAll(SetArgPointee<0>(corrupted), Return(hardware::BusStatus::kOk)))
      .WillOnce(DoAll(SetArgPointee<0>(truth), Return(hardware::BusStatus::kOk)))
      .WillOnce(DoAll(SetArgPointee<0>(truth), Return(hardware::BusStatus::kOk)));
  hardware::JointFeedbacks feedback;
  const auto start = ReadAgreedPositions(bus, {}, &feedback);
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR((*start)[kElbow], -0.4, 1e-12) << "a corrupted elbow reading became the goal";
}

TEST(StartupPosition, AStaleReadingIsNoReadingAndNoAgreementMeansNoStart) {
  ScriptedBus bus;
  auto stale = At(0.5, 1.2, -0.4, 0.1);
  stale[0].stale = true;  // the bus repeats the waist's last good value: it must not agree
  int read = 0;
  EXPECT_CALL(bus, ReadStates(_)).WillRepeatedly([&](hardware::JointFeedbacks* out) {
    *out = read++ == 0 ? At(0.5, 1.2, -0.4, 0.1) : stale;
    return hardware::BusStatus::kOk;
  });
  hardware::JointFeedbacks feedback;
  EXPECT_FALSE(ReadAgreedPositions(bus, {.max_reads = 10}, &feedback).has_value());
  EXPECT_EQ(read, 10);
}

TEST(StartupPosition, EachJointAgreesOnItsOwnGoodReadings) {
  // On a noisy line no read has every joint fresh twice in a row; each joint's own fresh
  // readings still agree, and a wrong one in between restarts only that joint's agreement.
  ScriptedBus bus;
  std::vector<hardware::JointFeedbacks> script(4, At(0.5, 1.2, -0.4, 0.1));
  script[0][1].stale = script[1][0].stale = script[2][1].stale = script[3][0].stale = true;
  script[1][2].position_rad = 0.35;  // passed the checksum, wrong
  int read = 0;
  EXPECT_CALL(bus, ReadStates(_)).WillRepeatedly([&](hardware::JointFeedbacks* out) {
    *out = script[std::min<std::size_t>(read++, script.size() - 1)];
    return hardware::BusStatus::kCorrupt;
  });
  hardware::JointFeedbacks feedback;
  const auto start = ReadAgreedPositions(bus, {}, &feedback);
  ASSERT_TRUE(start.has_value());
  EXPECT_EQ(read, 4);
  EXPECT_NEAR((*start)[kElbow], -0.4, 1e-12);
  EXPECT_NEAR((*start)[1], 1.2, 1e-12);
}

// Corrupted replies that time out make some control cycles late; a late, long step must not
// carry a joint past its goal (measured: up to 0.08 rad before, on the virtual bus).
TEST(MotionLimiterUnderLateCycles, ALongStepNeverOvershootsTheGoal) {
  MotionLimiter limiter = MotionLimiter::FromConfig(config::LoadRobotConfig(std::nullopt).motion());
  limiter.Reset(JointVector::Zero());
  const JointVector goal(0.5, 0.5, -0.5, 0.5);
  for (int step = 0; step < 400; ++step) {
    const double dt_s = step % 7 == 6 ? 0.08 : 0.01;  // every 7th cycle 80 ms late
    const JointVector& position = limiter.Step(goal, dt_s, 1.0);
    for (int j = 0; j < 4; ++j) {
      ASSERT_LE(position[j] / goal[j], 1.0 + 1e-12)
          << "joint " << j << " passed its goal at step " << step;
    }
  }
  EXPECT_TRUE(limiter.Arrived(goal, 1e-9));
}

TEST(InterruptedPick, TheRestartedControllerHoldsInSafeStopUntilAFaultReset) {
  const config::RobotConfig config = config::LoadRobotConfig(std::nullopt);
  RobotController controller(config, 1);
  const JointVector start(0.4, 1.0, -0.5, 0.2);
  std::int64_t now = 1'000'000;
  controller.Start(start, now);
  controller.HoldAfterInterruptedPick(now);
  EXPECT_EQ(controller.status().mode, RobotMode::kSafeStop);
  EXPECT_FALSE(controller.OnCommand(CommandKind::kPickingReadyMode, 0, now).applied);
  ControlOutput output;
  for (int i = 0; i < 100; ++i) {
    now += kCycleUs;
    output = controller.Tick(now, 0.01);
  }
  EXPECT_LT((output.setpoint - start).cwiseAbs().maxCoeff(), 1e-12) << "the held arm moved";
  EXPECT_FALSE(output.tools.cutter_on);
  EXPECT_TRUE(controller.status().safety.fault_latched);
}

}  // namespace
}  // namespace handpick::robot
