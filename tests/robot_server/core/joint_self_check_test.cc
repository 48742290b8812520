// The active self-check's phase machine over the real motion limiter, arm model and gravity
// model, against a small servo stand-in per joint: one that follows, one whose reading moves
// against its goal, one that does not move, and an arm whose shoulder direction is configured
// the wrong way round (its readings follow; only its gravity load tells); and the person's y/n
// for the joint gravity cannot judge.
#include "robot_server/core/joint_self_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "robot_server/core/motion_limiter.h"
#include "shared/config/config_loader.h"

namespace handpick::robot {
namespace {

using kinematics::DegToRad;

constexpr std::int64_t kTickUs = 10'000;
constexpr double kTickS = 0.01;

enum class ServoFault { kNone, kReversedReading, kStuck, kWrongDirection };

class JointSelfCheckTest : public ::testing::Test {
 protected:
  JointSelfCheckTest()
      : config_(config::LoadRobotConfig(std::nullopt)),
        arm_(kinematics::ArmModel::FromConfig(config_.arm())),
        gravity_(config_.servo_bus(), hardware::GeometryOf(config_.arm())),
        limiter_(MotionLimiter::FromConfig(config_.motion())) {}

  JointSelfCheck MakeCheck() const {
    const auto& m = config_.motion();
    return JointSelfCheck(
        config_.self_check(), arm_, gravity_,
        JointVector(DegToRad(m.waist().max_speed_deg_s()), DegToRad(m.shoulder().max_speed_deg_s()),
                    DegToRad(m.elbow().max_speed_deg_s()),
                    DegToRad(m.wrist_pitch().max_speed_deg_s())));
  }

  // The servos: each reading trails its goal by one cycle; loads come from gravity on the
  // physical arm, which mirrors a wrongly configured joint (its load is reported mirrored too).
  void Feed(const JointVector& goal, SelfCheckInput* input) {
    JointVector physical = previous_goal_;
    if (fault_ == ServoFault::kWrongDirection) physical[faulty_] = -physical[faulty_];
    const auto loads = gravity_.Loads({physical[0], physical[1], physical[2], physical[3]});
    for (int j = 0; j < 4; ++j) {
      input->position[j] = previous_goal_[j];
      input->load[j] = loads[j];
    }
    if (fault_ == ServoFault::kWrongDirection) input->load[faulty_] = -loads[faulty_];
    if (fault_ == ServoFault::kReversedReading) {
      input->position[faulty_] = 2 * start_[faulty_] - previous_goal_[faulty_];
    }
    if (fault_ == ServoFault::kStuck) input->position[faulty_] = start_[faulty_];
    previous_goal_ = goal;
  }

  // Runs the check from `pose` to its end, or for `max_cycles`; returns the cycles it took.
  int RunCheck(JointSelfCheck& check, const JointVector& pose, int max_cycles = 6000) {
    start_ = previous_goal_ = pose;
    limiter_.Reset(pose);
    check.Start(pose, now_);
    int cycles = 0;
    while (check.active() && cycles < max_cycles) {
      now_ += kTickUs;
      SelfCheckInput input;
      input.setpoint = limiter_.position();
      input.arrived = limiter_.Arrived(check.goal(), DegToRad(0.2));
      Feed(limiter_.position(), &input);
      if (check.Update(input, now_) == SelfCheckEvent::kQuestion) {
        check.DescribeQuestion(question_, sizeof question_);
        ++questions_;
      }
      // The person answers a moment after the question.
      if (answer_ && check.results()[check.joint()].verdict == JointCheckVerdict::kAwaitingAnswer &&
          ++answer_delay_ > 20) {
        EXPECT_TRUE(check.Answer(*answer_));
        answer_delay_ = 0;
      }
      limiter_.Step(check.goal(), kTickS, check.speed_scale());
      max_excursion_ = std::max(max_excursion_, (limiter_.position() - pose).cwiseAbs().maxCoeff());
      ++cycles;
    }
    return cycles;
  }

  config::RobotConfig config_;
  kinematics::ArmModel arm_;
  hardware::GravityLoadModel gravity_;
  MotionLimiter limiter_;
  ServoFault fault_ = ServoFault::kNone;
  int faulty_ = 1;
  JointVector start_ = JointVector::Zero();
  JointVector previous_goal_ = JointVector::Zero();
  double max_excursion_ = 0;
  std::optional<bool> answer_ = true;  // the person's y/n; empty = nobody answers
  int answer_delay_ = 0;
  int questions_ = 0;
  char question_[128] = "";
  std::int64_t now_ = 1'000'000;
  // Arm out, forearm down: the shoulder, elbow and wrist all carry gravity load.
  const JointVector ready_{0.2, DegToRad(40), DegToRad(-70), DegToRad(10)};
};

TEST_F(JointSelfCheckTest, AHealthyArmPassesEveryJointAndComesBack) {
  JointSelfCheck check = MakeCheck();
  ASSERT_TRUE(check.Blocker(ready_).empty()) << check.Blocker(ready_);
  const int cycles = RunCheck(check, ready_);
  ASSERT_FALSE(check.active()) << "the check never ended";
  EXPECT_TRUE(check.passed());
  for (int j = 0; j < 4; ++j) {
    const JointCheckResult& r = check.results()[j];
    char text[128];
    DescribeJointCheck(j, r, text, sizeof text);
    // The waist carries no gravity load: the person confirmed it.
    EXPECT_EQ(r.verdict, j == 0 ? JointCheckVerdict::kConfirmed : JointCheckVerdict::kPassed)
        << text;
    EXPECT_NEAR(r.moved_rad, r.step_rad, DegToRad(0.5)) << text;
    EXPECT_GT(r.max_lag_rad, 0) << text;
  }
  EXPECT_FALSE(check.results()[0].load_judged) << "the waist carries no gravity load";
  EXPECT_TRUE(check.results()[1].load_judged);
  EXPECT_TRUE(check.results()[2].load_judged);
  EXPECT_TRUE(check.goal().isApprox(ready_)) << "the arm is not sent back where it was";
  EXPECT_NEAR(max_excursion_, DegToRad(config_.self_check().step_deg()), 1e-9);
  // Four joints, each out and back at 10°/s with two dwells: a few seconds, not minutes.
  EXPECT_LT(cycles * kTickS, 20.0);
  EXPECT_EQ(questions_, 1) << "only the waist needs the person's eye";
  EXPECT_EQ(
      std::string(question_),
      "self-check: did the waist just turn counter-clockwise (seen from above)? answer y or n");
}

TEST_F(JointSelfCheckTest, APersonWhoSawTheWrongMotionFailsTheJoint) {
  answer_ = false;
  JointSelfCheck check = MakeCheck();
  RunCheck(check, ready_);
  EXPECT_EQ(check.results()[0].verdict, JointCheckVerdict::kDenied);
  EXPECT_EQ(check.results()[1].verdict, JointCheckVerdict::kPassed) << "the check went on";
  EXPECT_FALSE(check.passed());
}

TEST_F(JointSelfCheckTest, NoAnswerFailsTheJointAfterTheTimeoutAndTheArmGoesBack) {
  answer_.reset();
  config_.mutable_self_check()->set_confirm_timeout_ms(1000);
  JointSelfCheck check = MakeCheck();
  RunCheck(check, ready_);
  EXPECT_EQ(check.results()[0].verdict, JointCheckVerdict::kUnanswered);
  EXPECT_TRUE(check.goal().isApprox(ready_));
  EXPECT_FALSE(check.Answer(true)) << "no question waits any more";
}

TEST_F(JointSelfCheckTest, WithoutConfirmByEyeNothingIsAskedAndTheWaistIsReportedUnjudged) {
  config_.mutable_self_check()->set_confirm_by_eye(false);
  JointSelfCheck check = MakeCheck();
  RunCheck(check, ready_);
  EXPECT_EQ(questions_, 0);
  EXPECT_EQ(check.results()[0].verdict, JointCheckVerdict::kPassed);
  EXPECT_FALSE(check.results()[0].load_judged);
}

TEST_F(JointSelfCheckTest, AReadingThatMovesAgainstItsGoalIsCaught) {
  fault_ = ServoFault::kReversedReading;
  faulty_ = 2;
  JointSelfCheck check = MakeCheck();
  RunCheck(check, ready_);
  EXPECT_FALSE(check.passed());
  const JointCheckResult& r = check.results()[2];
  EXPECT_EQ(r.verdict, JointCheckVerdict::kReversed);
  EXPECT_LT(r.moved_rad * r.step_rad, 0) << "it moved the opposite way";
  EXPECT_EQ(check.results()[1].verdict, JointCheckVerdict::kPassed);
  char text[128];
  DescribeJointCheck(2, r, text, sizeof text);
  EXPECT_NE(std::string(text).find("self-check elbow: reading moved opposite: -"),
            std::string::npos)
      << text;
}

TEST_F(JointSelfCheckTest, AReadingThatStaysPutIsCaught) {
  fault_ = ServoFault::kStuck;
  faulty_ = 0;
  JointSelfCheck check = MakeCheck();
  RunCheck(check, ready_);
  EXPECT_EQ(check.results()[0].verdict, JointCheckVerdict::kNoFollow);
  EXPECT_GT(check.results()[0].max_lag_rad, DegToRad(4)) << "the lag shows it too";
  EXPECT_EQ(check.results()[3].verdict, JointCheckVerdict::kPassed);
}

TEST_F(JointSelfCheckTest, AWrongShoulderDirectionIsCaughtByItsGravityLoad) {
  fault_ = ServoFault::kWrongDirection;
  faulty_ = 1;
  JointSelfCheck check = MakeCheck();
  RunCheck(check, ready_);
  const JointCheckResult& r = check.results()[1];
  char text[128];
  DescribeJointCheck(1, r, text, sizeof text);
  EXPECT_EQ(r.verdict, JointCheckVerdict::kLoadDisagrees) << text;
  EXPECT_NEAR(r.moved_rad, r.step_rad, DegToRad(0.5)) << "its readings follow: " << text;
  EXPECT_LT(r.load * r.expected_load, 0) << text;
}

TEST_F(JointSelfCheckTest, RefusesAStepThatWouldComeNearAJointLimit) {
  JointSelfCheck check = MakeCheck();
  JointVector pose = ready_;
  pose[2] = arm_.joint(2).max_rad;  // at the top, and the range is wide: steps down
  EXPECT_TRUE(check.Blocker(pose).empty());
  pose = ready_;
  pose[0] = arm_.joint(0).max_rad - DegToRad(1);
  EXPECT_TRUE(check.Blocker(pose).empty()) << "the waist steps down, away from its limit";
  config_.mutable_self_check()->set_step_deg(20);
  config_.mutable_arm()->mutable_wrist_pitch()->set_min_deg(-10);
  config_.mutable_arm()->mutable_wrist_pitch()->set_max_deg(15);
  arm_ = kinematics::ArmModel::FromConfig(config_.arm());
  JointSelfCheck narrow = MakeCheck();
  const std::string reason(narrow.Blocker(ready_));
  EXPECT_NE(reason.find("wrist_pitch"), std::string::npos) << reason;
  EXPECT_NE(reason.find("too near its limits"), std::string::npos) << reason;
}

TEST_F(JointSelfCheckTest, AbortMarksTheRestAndStops) {
  JointSelfCheck check = MakeCheck();
  RunCheck(check, ready_, 300);  // the waist is done, the shoulder's turn has begun
  ASSERT_TRUE(check.active());
  check.Abort();
  EXPECT_FALSE(check.active());
  EXPECT_FALSE(check.passed());
  int aborted = 0;
  for (const auto& r : check.results()) aborted += r.verdict == JointCheckVerdict::kAborted;
  EXPECT_EQ(check.results()[0].verdict, JointCheckVerdict::kConfirmed);
  EXPECT_EQ(aborted, 3) << "the shoulder under test and the two not run";
}

TEST(JointCheckText, EveryLineFitsAFaultText) {
  JointCheckResult worst;
  worst.step_rad = -DegToRad(20);
  worst.moved_rad = DegToRad(-180);
  worst.max_lag_rad = DegToRad(360);
  worst.load = -1;
  worst.expected_load = -1.5;
  for (auto verdict : {JointCheckVerdict::kNoFollow, JointCheckVerdict::kReversed,
                       JointCheckVerdict::kFellShort, JointCheckVerdict::kLagging,
                       JointCheckVerdict::kLoadDisagrees, JointCheckVerdict::kPassed}) {
    worst.verdict = verdict;
    for (bool judged : {false, true}) {
      worst.load_judged = judged;
      char line[128];
      DescribeJointCheck(3, worst, line, sizeof line);
      EXPECT_LE(std::string(line).size(), 95u) << line;  // handpick_Fault::text
      char detail[128];
      DescribeJointMeasurement(worst, detail, sizeof detail);
      EXPECT_LE(std::string(detail).size(), 63u) << detail;  // handpick_SelfCheckItem::detail
    }
  }
}

}  // namespace
}  // namespace handpick::robot
