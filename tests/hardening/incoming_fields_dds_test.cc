// Every numeric field of the target sample, each tried with NaN, ±inf, huge and negative
// values, sent over real DDS to a real robot_server that is tracking: the robot counts each as
// a refused target (targets_rejected, a FAULT_BAD_TARGET fault) and no joint goal changes.
// Valid targets sent afterwards do move the goals, so "unchanged" is a real measurement.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "shared/dds/wall_clock.h"
#include "tests/support/dds_test_env.h"
#include "tests/hardening/hostile_operator.h"
#include "tests/hardening/incoming_field_names.h"
#include "tests/hardening/wire_numeric_fields.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"
#include "tests/system/target_injector.h"

namespace handpick::hardening {
namespace {

using namespace std::chrono_literals;
using system_testing::RobotObserver;

constexpr auto kSettle = 250ms;  // a refused target has had every chance to move the arm
constexpr double kGoalToleranceRad = 1e-6;

class IncomingFieldsDdsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = testing::TestDomain(0);
    observer_ = std::make_unique<RobotObserver>(domain_);
    robot_ = system_testing::StartRobot(
        domain_, kRobotId, {"--config", system_testing::QuickRobotConfigFile().string()});
    ASSERT_TRUE(observer_->WaitForStatus(
        kRobotId, [](const auto&) { return true; }, 30s))
        << "robot_server never published a status";
    dds::DdsFlags flags = testing::LoopbackFlags(domain_);
    flags.robot_id = kRobotId;
    system_testing::TargetInjector injector(flags, 20);
    ASSERT_TRUE(injector.BringToTracking(60s)) << "the robot did not reach tracking";
    operator_ = std::make_unique<HostileOperator>(flags, 50ms);
    operator_->Hold(300ms);  // this newer session now keeps the link alive
  }

  void TearDown() override {
    if (!robot_) return;
    EXPECT_EQ(system_testing::Stop(*robot_, 15s), 0) << "robot_server did not stop cleanly";
  }

  // The newest status stamped at least `settle` after `since_us`.
  handpick_RobotStatus StatusAfter(std::int64_t since_us) {
    const auto status = observer_->WaitForStatus(
        kRobotId, [&](const handpick_RobotStatus& s) { return s.time_us >= since_us; }, 10s);
    EXPECT_TRUE(status) << "no status after the sample";
    return status.value_or(handpick_RobotStatus{});
  }

  // Largest change of any arm joint's goal over the joint states since `since_us`.
  double MaxGoalChange(std::int64_t since_us, const handpick_JointState& before) {
    double change = 0;
    for (const auto& state : observer_->JointStates(kRobotId, since_us)) {
      for (int j = 0; j < 4; ++j) {
        change = std::max(change, std::abs(state.joints[j].goal_rad - before.joints[j].goal_rad));
      }
    }
    return change;
  }

  handpick_JointState LatestJoints() {
    const auto states = observer_->JointStates(kRobotId, dds::WallClockMicros() - 200'000);
    EXPECT_FALSE(states.empty()) << "no joint state in the last 200 ms";
    return states.empty() ? handpick_JointState{} : states.back();
  }

  static constexpr const char* kRobotId = "hard-fields";
  std::uint32_t domain_ = 0;
  std::unique_ptr<RobotObserver> observer_;
  std::unique_ptr<testing::ChildProcess> robot_;
  std::unique_ptr<HostileOperator> operator_;
};

TEST_F(IncomingFieldsDdsTest, EveryBadNumberInATargetIsRefusedAndNothingMoves) {
  const std::int64_t start_us = dds::WallClockMicros();
  std::uint64_t rejected = StatusAfter(start_us).targets_rejected;
  for (const NumericField& field : NumericFieldsOf(handpick_TargetPose_desc)) {
    for (const BadValue& bad : BadValuesFor(field.kind)) {
      const std::string what = NameOf(kTargetPoseNumbers, field) + " = " + bad.label;
      const handpick_JointState before = LatestJoints();
      handpick_TargetPose pose = operator_->ValidTarget(system_testing::kValidPositionM);
      WriteBadValue(&pose, field, bad);
      const std::int64_t sent_us = dds::WallClockMicros();
      operator_->SendThenHold(pose, kSettle);
      const auto status = StatusAfter(sent_us + std::chrono::microseconds(kSettle).count());
      EXPECT_EQ(status.targets_rejected, rejected + 1) << what << " was not refused";
      EXPECT_LE(MaxGoalChange(sent_us, before), kGoalToleranceRad) << what << " moved the arm";
      rejected = status.targets_rejected;
    }
  }
  const auto faults = observer_->Faults(kRobotId, start_us);
  EXPECT_TRUE(std::any_of(faults.begin(), faults.end(), [](const handpick_Fault& f) {
    return f.code == handpick_FAULT_BAD_TARGET && f.active;
  })) << "no FAULT_BAD_TARGET sample for the refused targets";

  // The control: the same target without the bad value is followed.
  const handpick_JointState before = LatestJoints();
  const std::int64_t sent_us = dds::WallClockMicros();
  // Streamed until the goals move, up to 10 s. A loaded machine may have stalled this test's
  // heartbeats past the robot's 200 ms hold: it then waits for a re-arm, as after a link loss.
  for (int slice = 0; slice < 20 && MaxGoalChange(sent_us, before) <= 0.01; ++slice) {
    const auto latest = observer_->LatestStatus(kRobotId);
    if (latest && latest->rearm_required) operator_->Rearm();
    operator_->Stream(system_testing::kValidPositionM, 500ms);
  }
  EXPECT_GT(MaxGoalChange(sent_us, before), 0.01) << "a valid target did not move the goals";
  EXPECT_EQ(StatusAfter(dds::WallClockMicros()).targets_rejected, rejected);
}

}  // namespace
}  // namespace handpick::hardening
