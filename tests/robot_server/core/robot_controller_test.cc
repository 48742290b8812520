// The controller end to end over the real kinematics and the built-in robot configuration:
// modes, tracking, link loss and re-arm, the pick, e-stop, servo faults, bad input.
#include "robot_server/core/robot_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "shared/config/config_loader.h"

namespace handpick::robot {
namespace {

using kinematics::DegToRad;
using kinematics::RadToDeg;

constexpr std::int64_t kTickUs = 10'000;
constexpr double kTickS = 0.01;
constexpr std::uint32_t kWire = 1;

class RobotControllerTest : public ::testing::Test {
 protected:
  RobotControllerTest() : config_(config::LoadRobotConfig(std::nullopt)) {}

  void SetUp() override { Make(); }

  void Make() {
    controller_ = std::make_unique<RobotController>(config_, kWire);
    controller_->Start(JointVector(0.1, 0.2, -0.3, 0.1), now_);
  }

  TargetSample Target(const Eigen::Vector3d& p) {
    TargetSample s;
    s.robot_id = config_.robot_id();
    s.wire_version = kWire;
    s.session_id = 77;
    s.sequence = ++sequence_;
    s.source_time_us = now_;
    s.capture_mono_us = s.send_mono_us = now_ + 1;
    s.position_m = p;
    s.approach_pitch_rad = pitch_offset_rad_;
    s.hand_present = true;
    return s;
  }

  // Ticks for `seconds`, feeding back the setpoint as an ideal servo would, and sending
  // `target` every tick when given.
  void Run(double seconds, const Eigen::Vector3d* target = nullptr) {
    const int ticks = static_cast<int>(seconds / kTickS);
    for (int i = 0; i < ticks; ++i) {
      now_ += kTickUs;
      if (target != nullptr) controller_->OnTarget(Target(*target), now_);
      controller_->OnFeedback(Feedback(), now_);
      last_ = controller_->Tick(now_, kTickS);
    }
  }

  hardware::JointFeedbacks Feedback() const {
    hardware::JointFeedbacks feedback{};
    const hardware::GravityLoadModel gravity(config_.servo_bus(),
                                             hardware::GeometryOf(config_.arm()));
    const auto& q = last_.setpoint;
    const auto loads = gravity.Loads({q[0], q[1], q[2], q[3]});
    for (int j = 0; j < 4; ++j) {
      feedback[j].position_rad = last_.setpoint[j];
      feedback[j].load = loads[j];
      feedback[j].temperature_c = 35;
      feedback[j].voltage_v = 12;
    }
    return feedback;
  }

  Eigen::Vector3d Gripper() const { return controller_->arm().ForwardPosition(last_.setpoint); }

  void TrackingOn(const Eigen::Vector3d& start) {
    ASSERT_TRUE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
    Run(4.0, &start);
    ASSERT_TRUE(controller_->OnCommand(CommandKind::kTrackingOn, 0, now_).applied);
  }

  std::vector<ControllerEvent> Events() {
    std::vector<ControllerEvent> events;
    ControllerEvent e;
    while (controller_->PopEvent(&e)) events.push_back(e);
    return events;
  }

  static bool HasEvent(const std::vector<ControllerEvent>& events, FaultCode code) {
    for (const auto& e : events) {
      if (e.code == code) return true;
    }
    return false;
  }

  config::RobotConfig config_;
  std::unique_ptr<RobotController> controller_;
  std::int64_t now_ = 1'000'000;
  std::uint64_t sequence_ = 0;
  double pitch_offset_rad_ = 0;
  ControlOutput last_;
  const Eigen::Vector3d fruit_{0.05, 0.36, 0.12};
};

TEST_F(RobotControllerTest, StartHoldsWhereTheServosAreWithoutAJump) {
  Run(0.5);
  EXPECT_EQ(controller_->status().mode, RobotMode::kIdle);
  EXPECT_TRUE(last_.setpoint.isApprox(JointVector(0.1, 0.2, -0.3, 0.1)));
}

TEST_F(RobotControllerTest, PickingReadyGoesToTheReadyPoint) {
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
  Run(5.0);
  EXPECT_LT((Gripper() - Eigen::Vector3d(0, 0.34, 0.09)).norm(), 1e-6);
}

TEST_F(RobotControllerTest, ZeroModeStraightensTheArmUp) {
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kZeroMode, 0, now_).applied);
  Run(5.0);
  EXPECT_TRUE(last_.setpoint.isApprox(JointVector(0, M_PI / 2, 0, 0), 1e-9));
  const Eigen::Vector3d tip = Gripper();
  EXPECT_NEAR(tip.z(), 0.053 + 0.200 + 0.179 + 0.140, 1e-9) << "straight up";
  EXPECT_NEAR(tip.head<2>().norm(), 0, 1e-9);
}

TEST_F(RobotControllerTest, TrackingFollowsTheHandsTarget) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  EXPECT_LT((Gripper() - fruit_).norm(), 1e-6);
  EXPECT_EQ(controller_->status().last_target_sequence, sequence_);
}

// The target's approach pitch is an offset from the arm's configured one (issue 12: the station
// sent 0 and tracking ignored arm.default_approach_pitch_deg).
TEST_F(RobotControllerTest, TrackingApproachesAtTheConfiguredPitchPlusTheTargetsOffset) {
  config_.mutable_arm()->set_default_approach_pitch_deg(-20);
  Make();
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  EXPECT_LT((Gripper() - fruit_).norm(), 1e-6);
  EXPECT_NEAR(controller_->arm().ForwardPose(last_.setpoint).approach_pitch_rad, -20 * M_PI / 180,
              1e-9);
  pitch_offset_rad_ = 10 * M_PI / 180;
  Run(3.0, &fruit_);
  EXPECT_LT((Gripper() - fruit_).norm(), 1e-6);
  EXPECT_NEAR(controller_->arm().ForwardPose(last_.setpoint).approach_pitch_rad, -10 * M_PI / 180,
              1e-9);
}

TEST_F(RobotControllerTest, TargetsAreNotFollowedWithTrackingOff) {
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
  Run(5.0, &fruit_);
  EXPECT_LT((Gripper() - Eigen::Vector3d(0, 0.34, 0.09)).norm(), 1e-6);
}

TEST_F(RobotControllerTest, BadTargetsAreRefusedWithAFaultAndNoMotion) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  Events();
  const JointVector before = last_.setpoint;
  const Eigen::Vector3d nan_target(std::numeric_limits<double>::quiet_NaN(), 0.3, 0.1);
  const Eigen::Vector3d outside(0.0, 0.9, 0.1);
  Run(0.1, &nan_target);
  Run(0.1, &outside);
  EXPECT_TRUE(last_.setpoint.isApprox(before, 1e-12));
  EXPECT_TRUE(HasEvent(Events(), FaultCode::kBadTarget));
  EXPECT_GE(controller_->status().targets_rejected, 20u);
}

TEST_F(RobotControllerTest, SilentOperatorMakesTheArmHoldAndReportIt) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  Events();
  Run(0.5);  // no targets: past the 200 ms deadline
  EXPECT_EQ(controller_->status().safety.link, LinkState::kLost);
  EXPECT_TRUE(HasEvent(Events(), FaultCode::kOperatorLost));
  EXPECT_LT(last_.speed_rad_s.maxCoeff(), 1e-9);
}

TEST_F(RobotControllerTest, ResumedStreamIsNotFollowedUntilReArmed) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  Run(0.5);
  const JointVector held = last_.setpoint;
  const Eigen::Vector3d elsewhere(-0.1, 0.3, 0.05);
  Run(1.0, &elsewhere);
  EXPECT_TRUE(last_.setpoint.isApprox(held, 1e-12)) << "moved before re-arm";
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kReArm, 0, now_).applied);
  Run(3.0, &elsewhere);
  EXPECT_LT((Gripper() - elsewhere).norm(), 1e-6);
}

// Engaging without a jump: a first target far from the arm (45° of waist from the ready point)
// is approached at motion.engage_speed_scale, said so, and followed at the set speed once
// within motion.engage_distance_deg.
class EngageTest : public RobotControllerTest {
 protected:
  // The fastest waist setpoint speed (deg/s) over `seconds` of following `target`, and how far
  // (deg) the waist still was from where it ended when that speed was first exceeded.
  double PeakWaistSpeedDegS(double seconds, const Eigen::Vector3d& target) {
    double peak = 0;
    for (int i = 0; i < static_cast<int>(seconds / kTickS); ++i) {
      const double before = last_.setpoint[0];
      Run(kTickS, &target);
      peak = std::max(peak, RadToDeg(std::abs(last_.setpoint[0] - before)) / kTickS);
    }
    return peak;
  }
  static bool HasText(const std::vector<ControllerEvent>& events, const std::string& text) {
    for (const auto& e : events) {
      if (std::string(e.message()).find(text) != std::string::npos) return true;
    }
    return false;
  }
  const Eigen::Vector3d ready_{0, 0.34, 0.09};
  const Eigen::Vector3d far_{0.34 * M_SQRT1_2, 0.34 * M_SQRT1_2, 0.09};  // waist 45°
  // Full set speed of the waist (90°/s × 0.8) and the approach speed (90°/s × 0.2).
  static constexpr double kSetWaistDegS = 72, kApproachWaistDegS = 18;
};

TEST_F(EngageTest, AFarFirstTargetIsApproachedSlowlyThenFollowedAtTheSetSpeed) {
  TrackingOn(ready_);
  Events();
  const double slow_phase_s = (45.0 - 15.0) / kApproachWaistDegS - 0.1;
  EXPECT_LE(PeakWaistSpeedDegS(slow_phase_s, far_), kApproachWaistDegS + 1e-6);
  const auto events = Events();
  EXPECT_TRUE(HasText(events, "target 45 deg from the arm (waist): approaching at 20 % speed"))
      << (events.empty() ? "no event" : events.front().message());
  EXPECT_TRUE(controller_->status().tracking);
  EXPECT_GT(PeakWaistSpeedDegS(2.0, far_), 2 * kApproachWaistDegS) << "never full speed again";
  EXPECT_TRUE(HasText(Events(), "engaged: within 15 deg"));
  EXPECT_LT((Gripper() - far_).norm(), 1e-6);
}

TEST_F(EngageTest, ANearFirstTargetIsFollowedAtTheSetSpeedAtOnce) {
  TrackingOn(ready_);
  Events();
  const Eigen::Vector3d near(0.34 * std::cos(DegToRad(80)), 0.34 * std::sin(DegToRad(80)), 0.09);
  EXPECT_GT(PeakWaistSpeedDegS(0.3, near), kApproachWaistDegS * 1.5);
  EXPECT_FALSE(HasText(Events(), "approaching"));
}

TEST_F(EngageTest, AFarTargetAfterAReArmIsApproachedSlowlyToo) {
  TrackingOn(ready_);
  Run(1.0, &ready_);
  Run(0.5);  // operator lost: holds, re-arm required
  Run(0.3, &far_);
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kReArm, 0, now_).applied);
  Events();
  EXPECT_LE(PeakWaistSpeedDegS(1.0, far_), kApproachWaistDegS + 1e-6);
  EXPECT_TRUE(HasText(Events(), "approaching at 20 % speed"));
}

TEST_F(EngageTest, ConfiguredToRefuseAFarTargetTurnsTrackingOffAndHolds) {
  config_.mutable_motion()->set_engage_far(config::ENGAGE_REFUSE);
  Make();
  TrackingOn(ready_);
  const JointVector held = last_.setpoint;
  Events();
  Run(1.0, &far_);
  EXPECT_FALSE(controller_->status().tracking);
  EXPECT_TRUE(last_.setpoint.isApprox(held, 1e-9)) << "moved toward a refused target";
  const auto events = Events();
  ASSERT_TRUE(HasEvent(events, FaultCode::kCommandRefused));
  EXPECT_TRUE(HasText(events, "tracking refused: target 45 deg from the arm (waist, over 15)"));
  // Tracking on again with the hand near the arm's pose follows as usual.
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kTrackingOn, 0, now_).applied);
  Run(3.0, &ready_);
  EXPECT_TRUE(controller_->status().tracking);
}

TEST_F(EngageTest, TheHandsReturnFarFromTheArmIsApproachedSlowly) {
  TrackingOn(ready_);
  Run(1.0, &ready_);
  TargetSample gone = Target(ready_);
  gone.hand_present = false;
  now_ += kTickUs;
  controller_->OnTarget(gone, now_);
  Events();
  EXPECT_LE(PeakWaistSpeedDegS(1.0, far_), kApproachWaistDegS + 1e-6);
  EXPECT_TRUE(HasText(Events(), "approaching"));
}

TEST_F(RobotControllerTest, ToleratedCorruptionReportsTheImplausibleReadingsDiscarded) {
  Run(0.1);
  Events();
  hardware::JointFeedbacks feedback = Feedback();
  feedback[1].stale = true;
  feedback[1].last_status = hardware::BusStatus::kCorrupt;
  feedback[1].consecutive_failures = 1;
  feedback[1].corrupt_replies = 3;
  feedback[1].implausible_readings = 2;
  now_ += kTickUs;
  controller_->OnFeedback(feedback, now_);
  bool reported = false;
  for (const ControllerEvent& e : Events()) {
    reported = reported || std::string(e.message())
                                   .find(
                                       "shoulder: 3 corrupt replies tolerated, "
                                       "last good reading kept (3 in all, 2 "
                                       "implausible readings)") != std::string::npos;
  }
  EXPECT_TRUE(reported);
}

TEST_F(RobotControllerTest, HarvestGesturePicksAndReturnsWhereTrackingLeftOff) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  const JointVector start = last_.setpoint;
  ASSERT_TRUE(controller_->OnHarvestGesture(now_).applied);
  Run(kTickS, &fruit_);
  EXPECT_EQ(controller_->status().mode, RobotMode::kPicking);
  bool cutter_ran = false;
  for (int i = 0; i < 3000 && controller_->status().mode == RobotMode::kPicking; ++i) {
    Run(kTickS, &fruit_);
    cutter_ran = cutter_ran || last_.tools.cutter_on;
  }
  EXPECT_EQ(controller_->status().mode, RobotMode::kPickingReady);
  EXPECT_EQ(controller_->status().fruits_picked, 1u);
  EXPECT_TRUE(cutter_ran);
  EXPECT_TRUE(last_.setpoint.isApprox(start, 1e-6));
  EXPECT_GT(controller_->status().last_pick_duration_s, 1.0);
}

TEST_F(RobotControllerTest, APickAskedForWhileMovingStartsAtTheHandsTarget) {
  TrackingOn(fruit_);
  const Eigen::Vector3d far_fruit(-0.15, 0.30, 0.20);
  Run(0.1, &far_fruit);  // the arm is on its way
  ASSERT_GT(last_.speed_rad_s.maxCoeff(), 0.01);
  ASSERT_TRUE(controller_->OnHarvestGesture(now_).applied);
  while (controller_->status().mode != RobotMode::kPicking && now_ < 10'000'000) {
    Run(kTickS, &far_fruit);
  }
  ASSERT_EQ(controller_->status().mode, RobotMode::kPicking);
  EXPECT_LT((Gripper() - far_fruit).norm(), 1e-6) << "the pick started short of the fruit";
}

// The operator tapped at one fruit while the arm was still on its way, then moved on: the arm
// comes to rest at the next fruit, which nobody tapped at, so the pick is refused there.
TEST_F(RobotControllerTest, APickWhereTheHandMovedOnBeforeTheArmArrivedIsRefused) {
  TrackingOn(fruit_);
  const Eigen::Vector3d tapped(-0.15, 0.30, 0.20);
  const Eigen::Vector3d next(0.05, 0.36, 0.05);
  Run(0.1, &tapped);  // the arm is on its way
  ASSERT_GT(last_.speed_rad_s.maxCoeff(), 0.01);
  ASSERT_TRUE(controller_->OnHarvestGesture(now_).applied);
  Events();
  Run(0.05, &tapped);
  while (now_ < 10'000'000 && controller_->status().mode != RobotMode::kPicking) {
    Run(kTickS, &next);
    if (HasEvent(Events(), FaultCode::kCommandRefused)) break;
  }
  EXPECT_NE(controller_->status().mode, RobotMode::kPicking)
      << "a pick started at a fruit the operator did not tap at";
  EXPECT_LT((Gripper() - next).norm(), 0.01) << "the arm follows the hand on";
}

TEST_F(RobotControllerTest, APickWhoseArmNeverSettlesIsRefused) {
  TrackingOn(fruit_);
  // The hand keeps sweeping, so the arm never comes to rest.
  const auto sweep = [this](int i) {
    const Eigen::Vector3d moving(0.1 * std::sin(i * 0.05), 0.34, 0.09);
    Run(kTickS, &moving);
  };
  for (int i = 0; i < 20; ++i) sweep(i);
  ASSERT_GT(last_.speed_rad_s.maxCoeff(), 0.01);
  ASSERT_TRUE(controller_->OnHarvestGesture(now_).applied);
  Events();
  for (int i = 20; i < 420; ++i) sweep(i);
  EXPECT_NE(controller_->status().mode, RobotMode::kPicking);
  EXPECT_TRUE(HasEvent(Events(), FaultCode::kCommandRefused));
}

TEST_F(RobotControllerTest, CommandsOtherThanEStopAreRefusedDuringAPick) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  ASSERT_TRUE(controller_->OnHarvestGesture(now_).applied);
  Run(kTickS, &fruit_);
  EXPECT_FALSE(controller_->OnCommand(CommandKind::kZeroMode, 0, now_).applied);
  EXPECT_FALSE(controller_->OnCommand(CommandKind::kTrackingOff, 0, now_).applied);
  EXPECT_TRUE(controller_->OnCommand(CommandKind::kEmergencyStop, 0, now_).applied);
}

TEST_F(RobotControllerTest, EmergencyStopAbortsThePickAndLatchesUntilReset) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  ASSERT_TRUE(controller_->OnHarvestGesture(now_).applied);
  Run(0.6, &fruit_);  // into the cut
  ASSERT_EQ(controller_->status().phase, HarvestPhase::kCut);
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kEmergencyStop, 0, now_).applied);
  Run(0.5, &fruit_);
  EXPECT_EQ(controller_->status().mode, RobotMode::kEmergencyStop);
  EXPECT_FALSE(last_.tools.cutter_on);
  EXPECT_EQ(controller_->status().picks_aborted, 1u);
  EXPECT_FALSE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kFaultReset, 0, now_).applied);
  EXPECT_EQ(controller_->status().mode, RobotMode::kIdle);
}

TEST_F(RobotControllerTest, OverheatedServoStopsTheArmNamingTheJoint) {
  TrackingOn(fruit_);
  Run(1.0, &fruit_);
  Events();
  hardware::JointFeedbacks hot = Feedback();
  hot[2].temperature_c = 80;
  controller_->OnFeedback(hot, now_);
  EXPECT_EQ(controller_->status().mode, RobotMode::kSafeStop);
  const auto events = Events();
  ASSERT_TRUE(HasEvent(events, FaultCode::kServoOverheat));
  for (const auto& e : events) {
    if (e.code == FaultCode::kServoOverheat) {
      EXPECT_EQ(e.joint, 2);
      EXPECT_NE(e.message().find("elbow"), std::string_view::npos) << e.message();
    }
  }
}

TEST_F(RobotControllerTest, PickIsRefusedOutsidePickingReady) {
  EXPECT_FALSE(controller_->OnHarvestGesture(now_).applied);
  EXPECT_TRUE(HasEvent(Events(), FaultCode::kCommandRefused));
}

TEST_F(RobotControllerTest, SpeedOutsideItsRangeIsRefused) {
  EXPECT_FALSE(controller_->OnCommand(CommandKind::kSetSpeed, 0, now_).applied);
  EXPECT_FALSE(controller_->OnCommand(CommandKind::kSetSpeed, 1.5, now_).applied);
  EXPECT_FALSE(
      controller_->OnCommand(CommandKind::kSetSpeed, std::numeric_limits<double>::quiet_NaN(), now_)
          .applied);
  EXPECT_TRUE(controller_->OnCommand(CommandKind::kSetSpeed, 0.3, now_).applied);
  EXPECT_DOUBLE_EQ(controller_->status().speed_scale, 0.3);
}

TEST_F(RobotControllerTest, LongSilenceGoesToTheConfiguredSafePose) {
  config_.mutable_safety()->set_safe_state(config::SAFE_ZERO_POSE);
  Make();
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  Run(8.0);
  EXPECT_EQ(controller_->status().safety.link, LinkState::kTimedOut);
  EXPECT_TRUE(last_.setpoint.isApprox(JointVector(0, M_PI / 2, 0, 0), 1e-9));
}

// Events raised since the last call, as text.
std::vector<std::string> Drain(RobotController& controller) {
  std::vector<std::string> texts;
  ControllerEvent event;
  while (controller.PopEvent(&event)) texts.emplace_back(event.message());
  return texts;
}

bool AnyContains(const std::vector<std::string>& texts, const std::string& part) {
  return std::any_of(texts.begin(), texts.end(),
                     [&](const std::string& t) { return t.find(part) != std::string::npos; });
}

TEST_F(RobotControllerTest, SelfCheckStepsEachJointAndReportsItByName) {
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
  Run(4.0, &fruit_);
  const JointVector ready = last_.setpoint;
  Drain(*controller_);
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kSelfCheck, 0, now_).applied);
  const SelfCheck& check = controller_->status().self_check;
  EXPECT_EQ(check.communication, CheckResult::kPass);
  EXPECT_EQ(check.hand_source, CheckResult::kPass);
  EXPECT_EQ(check.workspace, CheckResult::kPass);
  EXPECT_EQ(check.joint_motion, CheckResult::kRunning);
  EXPECT_FALSE(controller_->OnCommand(CommandKind::kZeroMode, 0, now_).applied)
      << "a mode command would take the arm away mid-check";
  double farthest = 0;
  int answers = 0;
  for (int i = 0; i < 3000 && check.joint_motion == CheckResult::kRunning; ++i) {
    Run(kTickS, &fruit_);
    farthest = std::max(farthest, (last_.setpoint - ready).cwiseAbs().maxCoeff());
    if (check.joints[0].verdict == JointCheckVerdict::kAwaitingAnswer) {
      EXPECT_TRUE(controller_->OnCommand(CommandKind::kConfirmYes, 0, now_).applied);
      ++answers;
    }
  }
  EXPECT_EQ(answers, 1);
  EXPECT_FALSE(controller_->OnCommand(CommandKind::kConfirmYes, 0, now_).applied)
      << "no question waits";
  EXPECT_EQ(check.joint_motion, CheckResult::kPass);
  EXPECT_NEAR(farthest, DegToRad(config_.self_check().step_deg()), 1e-6);
  const auto events = Drain(*controller_);
  EXPECT_TRUE(AnyContains(events, "self-check: did the waist just turn counter-clockwise"));
  EXPECT_TRUE(AnyContains(events, "self-check waist: confirmed by eye: +"));
  for (const char* name : {"shoulder", "elbow", "wrist_pitch"}) {
    EXPECT_TRUE(AnyContains(events, std::string("self-check ") + name + ": passed: +")) << name;
  }
  EXPECT_TRUE(AnyContains(events, "self-check passed"));
  Run(1.0, &fruit_);
  EXPECT_TRUE(last_.setpoint.isApprox(ready, 1e-9)) << "the arm is back at the ready pose";
  Run(1.0);  // operator silent
  controller_->OnCommand(CommandKind::kSelfCheck, 0, now_);
  EXPECT_EQ(controller_->status().self_check.hand_source, CheckResult::kFail);
}

TEST_F(RobotControllerTest, EmergencyStopDuringTheSelfCheckHoldsTheArm) {
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
  Run(4.0, &fruit_);
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kSelfCheck, 0, now_).applied);
  Run(0.7, &fruit_);  // the waist is stepping out
  ASSERT_TRUE(controller_->status().arm_moving);
  Drain(*controller_);
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kEmergencyStop, 0, now_).applied);
  Run(0.5, &fruit_);
  const JointVector held = last_.setpoint;
  Run(2.0, &fruit_);
  EXPECT_TRUE(last_.setpoint.isApprox(held, 1e-12)) << "the arm moved after the e-stop";
  EXPECT_EQ(controller_->status().mode, RobotMode::kEmergencyStop);
  EXPECT_EQ(controller_->status().self_check.joint_motion, CheckResult::kFail);
  EXPECT_TRUE(AnyContains(Drain(*controller_), "self-check aborted (emergency stop)"));
}

TEST_F(RobotControllerTest, OperatorLinkLossDuringTheSelfCheckEndsItAndHolds) {
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
  Run(4.0, &fruit_);
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kSelfCheck, 0, now_).applied);
  Run(1.5, &fruit_);
  Run(1.5);  // silent
  const JointVector held = last_.setpoint;
  Run(1.0);
  EXPECT_TRUE(last_.setpoint.isApprox(held, 1e-12));
  EXPECT_EQ(controller_->status().self_check.joint_motion, CheckResult::kFail);
  EXPECT_TRUE(AnyContains(Drain(*controller_), "self-check aborted (operator link lost)"));
}

TEST_F(RobotControllerTest, SelfCheckRefusesWhileTrackingOrHoldingAFruit) {
  TrackingOn(fruit_);
  Run(3.0, &fruit_);
  const CommandResult tracking = controller_->OnCommand(CommandKind::kSelfCheck, 0, now_);
  EXPECT_FALSE(tracking.applied);
  EXPECT_EQ(tracking.reason, "tracking is on; switch it off first");
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kPick, 0, now_).applied);
  for (int i = 0; i < 500 && controller_->status().phase != HarvestPhase::kCut; ++i) {
    Run(kTickS, &fruit_);
  }
  ASSERT_EQ(controller_->status().phase, HarvestPhase::kCut) << "the gripper never closed";
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kEmergencyStop, 0, now_).applied);
  Run(0.5, &fruit_);
  const CommandResult holding = controller_->OnCommand(CommandKind::kSelfCheck, 0, now_);
  EXPECT_FALSE(holding.applied);
  EXPECT_EQ(holding.reason, "the gripper is closed and may hold a fruit; open it first");
}

TEST_F(RobotControllerTest, SelfCheckBeforeTrackingRunsOnceThenTrackingIsAllowed) {
  config_.mutable_self_check()->set_before_tracking(true);
  Make();
  ASSERT_TRUE(controller_->OnCommand(CommandKind::kPickingReadyMode, 0, now_).applied);
  Run(4.0, &fruit_);
  const CommandResult first = controller_->OnCommand(CommandKind::kTrackingOn, 0, now_);
  EXPECT_FALSE(first.applied);
  EXPECT_NE(first.reason.find("the self-check runs first"), std::string_view::npos);
  EXPECT_EQ(controller_->status().self_check.joint_motion, CheckResult::kRunning);
  const SelfCheck& check = controller_->status().self_check;
  for (int i = 0; i < 3000 && check.joint_motion == CheckResult::kRunning; ++i) {
    Run(kTickS, &fruit_);
    if (check.joints[0].verdict == JointCheckVerdict::kAwaitingAnswer) {
      controller_->OnCommand(CommandKind::kConfirmYes, 0, now_);
    }
  }
  ASSERT_EQ(controller_->status().self_check.joint_motion, CheckResult::kPass);
  EXPECT_TRUE(controller_->OnCommand(CommandKind::kTrackingOn, 0, now_).applied);
}

TEST(RobotControllerConfig, PoseOutsideTheJointLimitsIsRefusedAtStartUp) {
  config::RobotConfig config = config::LoadRobotConfig(std::nullopt);
  config.mutable_harvest()->mutable_basket_pose()->set_elbow(30);  // elbow limits are −150…0°
  try {
    RobotController controller(config, kWire);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("harvest.basket_pose.elbow"), std::string::npos)
        << e.what();
  }
}

TEST(RobotControllerConfig, UnreachableReadyPointIsRefusedAtStartUp) {
  config::RobotConfig config = config::LoadRobotConfig(std::nullopt);
  config.mutable_harvest()->mutable_ready_position()->set_y_m(1.5);
  EXPECT_THROW(RobotController(config, kWire), config::ConfigError);
}

}  // namespace
}  // namespace handpick::robot
