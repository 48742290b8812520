// The pick runs its steps in the seed's order with the right tool commands, ends where
// tracking left off, and aborts safely on timeouts and on demand.
#include "robot_server/core/harvest_sequencer.h"

#include <gtest/gtest.h>

#include <vector>

namespace handpick::robot {
namespace {

constexpr std::int64_t kMs = 1000;

class HarvestSequencerTest : public ::testing::Test {
 protected:
  HarvestSequencerTest() : sequencer_(Config()) {
    plan_.start = JointVector(1.5, 0.9, -1.0, 0.1);
    plan_.retreat = JointVector(1.5, 0.8, -1.1, 0.3);
    plan_.basket = JointVector(-1.0, 1.4, -1.0, -0.3);
  }
  static config::HarvestConfig Config() {
    config::HarvestConfig c;  // proto defaults: settle 400 ms, cut 800 ms, timeout 6 s
    return c;
  }
  // Runs the pick with the arm arriving `arrive_ms` after each motion step starts.
  std::vector<HarvestStep> RunPick(std::int64_t arrive_ms) {
    std::vector<HarvestStep> steps;
    sequencer_.Start(plan_, 0);
    HarvestPhase phase = sequencer_.phase();
    std::int64_t phase_start = 0;
    for (std::int64_t t = 0; t < 60'000 * kMs; t += 10 * kMs) {
      const bool arrived = t - phase_start >= arrive_ms * kMs;
      HarvestStep step = sequencer_.Update(t, arrived);
      if (step.phase != phase) {
        phase = step.phase;
        phase_start = t;
      }
      steps.push_back(step);
      if (step.finished != PickOutcome::kNone) break;
    }
    return steps;
  }
  HarvestSequencer sequencer_;
  PickPlan plan_;
};

TEST_F(HarvestSequencerTest, PhasesRunInTheSeedsOrder) {
  std::vector<HarvestPhase> order;
  for (const HarvestStep& s : RunPick(300)) {
    if (order.empty() || order.back() != s.phase) order.push_back(s.phase);
  }
  const std::vector<HarvestPhase> expected = {HarvestPhase::kGrip,     HarvestPhase::kCut,
                                              HarvestPhase::kTwist,    HarvestPhase::kRetreat,
                                              HarvestPhase::kToBasket, HarvestPhase::kRelease,
                                              HarvestPhase::kReturn,   HarvestPhase::kIdle};
  EXPECT_EQ(order, expected);
}

TEST_F(HarvestSequencerTest, CompletesAtTheStartPoseWithRestingTools) {
  const auto steps = RunPick(300);
  const HarvestStep& last = steps.back();
  EXPECT_EQ(last.finished, PickOutcome::kCompleted);
  EXPECT_EQ(last.joint_goal, plan_.start);
  EXPECT_FALSE(last.tools.cutter_on);
  EXPECT_DOUBLE_EQ(last.tools.gripper_deg, Config().gripper_open_deg());
  EXPECT_GT(sequencer_.last_duration_s(), 2.0);
}

TEST_F(HarvestSequencerTest, CutterRunsOnlyDuringTheCutWhileTheGripperHolds) {
  for (const HarvestStep& s : RunPick(300)) {
    EXPECT_EQ(s.tools.cutter_on, s.phase == HarvestPhase::kCut) << HarvestPhaseName(s.phase);
    if (s.phase == HarvestPhase::kCut) {
      EXPECT_DOUBLE_EQ(s.tools.gripper_deg, Config().gripper_closed_deg());
    }
  }
}

TEST_F(HarvestSequencerTest, MotionStepsGoToTheirPlannedPoses) {
  for (const HarvestStep& s : RunPick(300)) {
    if (s.phase == HarvestPhase::kRetreat) {
      EXPECT_EQ(s.joint_goal, plan_.retreat);
    } else if (s.phase == HarvestPhase::kToBasket || s.phase == HarvestPhase::kRelease) {
      EXPECT_EQ(s.joint_goal, plan_.basket);
    }
  }
}

TEST_F(HarvestSequencerTest, AnArmThatNeverArrivesAbortsOnTheStepTimeout) {
  const auto steps = RunPick(1'000'000);
  const HarvestStep& last = steps.back();
  EXPECT_EQ(last.finished, PickOutcome::kAborted);
  EXPECT_EQ(last.abort_reason, AbortReason::kStepTimeout);
  EXPECT_FALSE(last.tools.cutter_on);
  EXPECT_EQ(last.joint_goal, plan_.retreat) << "holds where the stuck step was heading";
  EXPECT_FALSE(sequencer_.active());
}

TEST_F(HarvestSequencerTest, AbortDuringTheCutStopsTheCutterAndHolds) {
  sequencer_.Start(plan_, 0);
  HarvestStep step;
  for (std::int64_t t = 0; step.phase != HarvestPhase::kCut; t += 10 * kMs) {
    step = sequencer_.Update(t, true);
  }
  ASSERT_TRUE(step.tools.cutter_on);
  const JointVector here(1.4, 0.9, -1.0, 0.1);
  const HarvestStep aborted = sequencer_.Abort(AbortReason::kEmergencyStop, here, 700 * kMs);
  EXPECT_EQ(aborted.finished, PickOutcome::kAborted);
  EXPECT_EQ(aborted.abort_reason, AbortReason::kEmergencyStop);
  EXPECT_FALSE(aborted.tools.cutter_on);
  EXPECT_EQ(aborted.joint_goal, here);
  EXPECT_NEAR(sequencer_.last_duration_s(), 0.7, 1e-9);
}

TEST_F(HarvestSequencerTest, IdleSequencerIgnoresUpdatesAndAborts) {
  EXPECT_FALSE(sequencer_.active());
  EXPECT_EQ(sequencer_.Update(0, true).finished, PickOutcome::kNone);
  EXPECT_EQ(sequencer_.Abort(AbortReason::kCommand, plan_.start, 0).finished, PickOutcome::kNone);
}

TEST(HarvestNames, EveryPhaseAndReasonHasText) {
  for (int p = 0; p <= static_cast<int>(HarvestPhase::kReturn); ++p) {
    EXPECT_NE(HarvestPhaseName(static_cast<HarvestPhase>(p)), "unknown");
  }
  for (int r = 0; r <= static_cast<int>(AbortReason::kCommand); ++r) {
    EXPECT_NE(AbortReasonName(static_cast<AbortReason>(r)), "unknown");
  }
}

// Write-ahead for the pick journal: a new phase's goal and tools wait for its record.
TEST_F(HarvestSequencerTest, ANewPhaseWaitsForItsRecordHoldingThePhaseBefore) {
  sequencer_.RecordPhasesBeforeActing();
  sequencer_.Start(plan_, 0);
  EXPECT_EQ(sequencer_.phase_to_record(), HarvestPhase::kGrip);
  EXPECT_EQ(sequencer_.phase(), HarvestPhase::kIdle);
  HarvestStep step = sequencer_.Update(500 * kMs, true);  // past the settle time: still held
  EXPECT_EQ(step.phase, HarvestPhase::kIdle);
  EXPECT_EQ(step.joint_goal, plan_.start);
  EXPECT_EQ(step.tools.gripper_deg, sequencer_.RestTools().gripper_deg);
  sequencer_.ConfirmPhaseRecorded(510 * kMs);
  EXPECT_EQ(sequencer_.phase(), HarvestPhase::kGrip);
  step = sequencer_.Update(520 * kMs, true);
  EXPECT_EQ(step.phase, HarvestPhase::kGrip);
  EXPECT_NE(step.tools.gripper_deg, sequencer_.RestTools().gripper_deg);  // closing now
  // The grip's settle time counts from its record, not from when it was entered.
  step = sequencer_.Update((510 + 390) * kMs, true);
  EXPECT_EQ(sequencer_.phase_to_record(), HarvestPhase::kGrip);
  step = sequencer_.Update((510 + 410) * kMs, true);
  EXPECT_EQ(sequencer_.phase_to_record(), HarvestPhase::kCut);
  EXPECT_EQ(step.phase, HarvestPhase::kGrip);
  EXPECT_FALSE(step.tools.cutter_on) << "the cutter waits for the cut's record";
  sequencer_.ConfirmPhaseRecorded(930 * kMs);
  EXPECT_TRUE(sequencer_.Update(940 * kMs, true).tools.cutter_on);
}

TEST_F(HarvestSequencerTest, ARecordThatNeverComesAbortsAtTheStepTimeoutHoldingStill) {
  sequencer_.RecordPhasesBeforeActing();
  sequencer_.Start(plan_, 0);
  HarvestStep step = sequencer_.Update(5'000 * kMs, true);
  EXPECT_EQ(step.finished, PickOutcome::kNone);
  step = sequencer_.Update(6'100 * kMs, true);
  EXPECT_EQ(step.finished, PickOutcome::kAborted);
  EXPECT_EQ(step.abort_reason, AbortReason::kStepTimeout);
  EXPECT_EQ(step.joint_goal, plan_.start);
  EXPECT_FALSE(step.tools.cutter_on);
}

TEST_F(HarvestSequencerTest, WithRecordsConfirmedAtOnceThePickRunsAsWithout) {
  sequencer_.RecordPhasesBeforeActing();
  sequencer_.Start(plan_, 0);
  std::vector<HarvestPhase> order;
  for (std::int64_t t = 0; t < 60'000 * kMs; t += 10 * kMs) {
    sequencer_.ConfirmPhaseRecorded(t);
    const HarvestStep step = sequencer_.Update(t, true);
    if (order.empty() || order.back() != step.phase) order.push_back(step.phase);
    if (step.finished != PickOutcome::kNone) {
      EXPECT_EQ(step.finished, PickOutcome::kCompleted);
      break;
    }
  }
  const std::vector<HarvestPhase> expected = {HarvestPhase::kGrip,     HarvestPhase::kCut,
                                              HarvestPhase::kTwist,    HarvestPhase::kRetreat,
                                              HarvestPhase::kToBasket, HarvestPhase::kRelease,
                                              HarvestPhase::kReturn,   HarvestPhase::kIdle};
  EXPECT_EQ(order, expected);
}

}  // namespace
}  // namespace handpick::robot
