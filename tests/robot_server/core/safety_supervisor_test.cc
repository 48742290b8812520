// Link loss, hold, safe state, re-arm, e-stop and fault latches.
#include "robot_server/core/safety_supervisor.h"

#include <gtest/gtest.h>

namespace handpick::robot {
namespace {

constexpr std::int64_t kMs = 1000;

class SafetySupervisorTest : public ::testing::Test {
 protected:
  SafetySupervisorTest() : supervisor_(Config()) {}
  static config::SafetyConfig Config() {
    config::SafetyConfig c;
    c.set_target_deadline_ms(200);
    c.set_safe_state_after_ms(2000);
    return c;
  }
  SafetySupervisor supervisor_;
};

TEST_F(SafetySupervisorTest, NothingIsAllowedBeforeTheOperatorIsSeen) {
  const SafetyDecision d = supervisor_.Evaluate(0);
  EXPECT_EQ(d.link, LinkState::kNever);
  EXPECT_FALSE(d.tracking_allowed);
}

TEST_F(SafetySupervisorTest, TrackingWhileSamplesArriveWithinTheDeadline) {
  for (std::int64_t t = 0; t < 1000 * kMs; t += 10 * kMs) {
    supervisor_.OnOperatorSample(t);
    EXPECT_TRUE(supervisor_.Evaluate(t + 5 * kMs).tracking_allowed);
  }
}

TEST_F(SafetySupervisorTest, SilencePastTheDeadlineHoldsThenGoesSafe) {
  supervisor_.OnOperatorSample(0);
  EXPECT_EQ(supervisor_.Evaluate(200 * kMs).link, LinkState::kOk);
  EXPECT_EQ(supervisor_.Evaluate(201 * kMs).link, LinkState::kLost);
  EXPECT_FALSE(supervisor_.Evaluate(201 * kMs).tracking_allowed);
  EXPECT_EQ(supervisor_.Evaluate(2001 * kMs).link, LinkState::kTimedOut);
}

TEST_F(SafetySupervisorTest, ResumedStreamNeedsAnExplicitReArm) {
  supervisor_.OnOperatorSample(0);
  supervisor_.Evaluate(500 * kMs);
  supervisor_.OnOperatorSample(600 * kMs);
  SafetyDecision d = supervisor_.Evaluate(601 * kMs);
  EXPECT_EQ(d.link, LinkState::kOk);
  EXPECT_TRUE(d.rearm_required);
  EXPECT_FALSE(d.tracking_allowed);
  EXPECT_TRUE(supervisor_.OnReArm(602 * kMs));
  EXPECT_TRUE(supervisor_.Evaluate(603 * kMs).tracking_allowed);
}

TEST_F(SafetySupervisorTest, ReArmIsRefusedWhileTheLinkIsDown) {
  supervisor_.OnOperatorSample(0);
  supervisor_.Evaluate(500 * kMs);
  EXPECT_FALSE(supervisor_.OnReArm(500 * kMs));
  EXPECT_TRUE(supervisor_.Evaluate(500 * kMs).rearm_required);
}

TEST_F(SafetySupervisorTest, EmergencyStopLatchesUntilReset) {
  supervisor_.OnOperatorSample(0);
  supervisor_.OnEmergencyStop();
  for (std::int64_t t = 10 * kMs; t < 150 * kMs; t += 10 * kMs) {
    supervisor_.OnOperatorSample(t);
    EXPECT_TRUE(supervisor_.Evaluate(t).estop_latched);
    EXPECT_FALSE(supervisor_.Evaluate(t).tracking_allowed);
  }
  EXPECT_TRUE(supervisor_.OnFaultReset(150 * kMs));
  EXPECT_TRUE(supervisor_.Evaluate(150 * kMs).tracking_allowed);
}

TEST_F(SafetySupervisorTest, ServoFaultLatchesUntilReset) {
  supervisor_.OnOperatorSample(0);
  supervisor_.OnServoFault();
  EXPECT_TRUE(supervisor_.Evaluate(1 * kMs).fault_latched);
  EXPECT_FALSE(supervisor_.Evaluate(1 * kMs).tracking_allowed);
  EXPECT_TRUE(supervisor_.OnFaultReset(2 * kMs));
  EXPECT_FALSE(supervisor_.Evaluate(3 * kMs).fault_latched);
}

TEST_F(SafetySupervisorTest, FaultResetIsRefusedWithoutTheOperator) {
  supervisor_.OnOperatorSample(0);
  supervisor_.OnEmergencyStop();
  EXPECT_FALSE(supervisor_.OnFaultReset(5000 * kMs));
  EXPECT_TRUE(supervisor_.Evaluate(5000 * kMs).estop_latched);
}

}  // namespace
}  // namespace handpick::robot
