// Closed-form IK and the four-step selection: round trips, branch recovery, every refusal
// reason, invalid input, and the smoothness preference.
#include "shared/kinematics/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shared/config/config_loader.h"
#include "tests/shared/kinematics/reachable_targets.h"

namespace handpick::kinematics {
namespace {

constexpr double kExactM = 1e-9;

class InverseKinematicsTest : public ::testing::Test {
 protected:
  // A solver on the seed's arm with `edit` applied to the default config.
  template <typename Edit>
  static InverseKinematics SolverWith(Edit edit) {
    config::ArmConfig config = config::LoadRobotConfig(std::nullopt).arm();
    edit(config);
    return InverseKinematics(ArmModel::FromConfig(config));
  }

  IkResult Solve(const Eigen::Vector3d& p, double pitch_deg,
                 const JointVector& from = JointVector::Zero()) const {
    return ik_.Solve(IkTarget{p, DegToRad(pitch_deg)}, from);
  }

  InverseKinematics ik_{testing::DefaultArm()};
};

TEST_F(InverseKinematicsTest, ForwardOfSolutionHitsThousandsOfRandomTargetsExactly) {
  const auto samples = testing::SampleReachableTargets(ik_.model(), 5000, 1);
  const JointVector neutral(M_PI / 2, M_PI / 4, -M_PI / 2, M_PI / 4);
  for (const auto& sample : samples) {
    const IkResult result = ik_.Solve(sample.target, neutral);
    ASSERT_TRUE(result.ok()) << StatusMessage(result.status) << " for joints "
                             << sample.joints_rad.transpose();
    const ArmPose pose = ik_.model().ForwardPose(result.joints_rad());
    ASSERT_LE((pose.position_m - sample.target.position_m).norm(), kExactM);
    ASSERT_NEAR(
        std::remainder(pose.approach_pitch_rad - sample.target.approach_pitch_rad, 2 * M_PI), 0,
        1e-12);
    ASSERT_TRUE(ik_.model().WithinJointLimits(result.joints_rad()));
  }
}

TEST_F(InverseKinematicsTest, StartingFromTheJointsThatMadeTheTargetRecoversThem) {
  int reaching_back = 0;
  for (const auto& sample : testing::SampleReachableTargets(ik_.model(), 5000, 2)) {
    const IkResult result = ik_.Solve(sample.target, sample.joints_rad);
    ASSERT_TRUE(result.ok()) << StatusMessage(result.status);
    ASSERT_LE((result.joints_rad() - sample.joints_rad).cwiseAbs().maxCoeff(), 1e-7)
        << "from " << sample.joints_rad.transpose() << " got " << result.joints_rad().transpose();
    if (result.candidates[result.selected].facing == Facing::kBack) ++reaching_back;
  }
  // About 16 % of admissible joint vectors reach back over the waist axis (DESIGN.md).
  EXPECT_GT(reaching_back, 400);
}

TEST_F(InverseKinematicsTest, ReachingBackOverTheWaistAxisUsesTheOppositeWaistAngle) {
  const JointVector q(DegToRad(30), DegToRad(150), DegToRad(-40), DegToRad(-20));
  const ArmPose pose = ik_.model().ForwardPose(q);
  const double toward_target = std::atan2(pose.position_m.y(), pose.position_m.x());
  ASSERT_NEAR(std::abs(std::remainder(toward_target - q[kWaist], 2 * M_PI)), M_PI, 1e-12);
  const IkResult result =
      ik_.Solve(IkTarget{pose.position_m, pose.approach_pitch_rad}, JointVector::Zero());
  ASSERT_TRUE(result.ok()) << StatusMessage(result.status);
  EXPECT_EQ(result.candidates[result.selected].facing, Facing::kBack);
  EXPECT_LE((result.joints_rad() - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(InverseKinematicsTest, EnumeratesBothElbowsOfBothFacingsWithVerdicts) {
  const IkResult result = Solve({0.0, 0.34, 0.09}, 0);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result.candidate_count, 4);
  const IkCandidate& chosen = result.candidates[result.selected];
  EXPECT_EQ(chosen.facing, Facing::kFront);
  EXPECT_EQ(chosen.elbow, Elbow::kNegative);
  EXPECT_TRUE(std::isfinite(chosen.motion_cost));
  const IkCandidate& mirror = result.candidates[1];
  EXPECT_EQ(mirror.verdict, IkStatus::kJointLimit);
  EXPECT_LE(mirror.position_error_m, kExactM);  // a true solution, refused only by step 3
  EXPECT_NE(mirror.violated_joint, -1);
  EXPECT_EQ(result.candidates[2].verdict, IkStatus::kOutOfReach);
  EXPECT_EQ(result.candidates[3].verdict, IkStatus::kOutOfReach);
}

TEST_F(InverseKinematicsTest, DefaultPitchComesFromTheConfig) {
  const InverseKinematics down =
      SolverWith([](config::ArmConfig& c) { c.set_default_approach_pitch_deg(-90); });
  const IkResult result = down.Solve(Eigen::Vector3d(0.25, 0.1, 0.0), JointVector::Zero());
  ASSERT_TRUE(result.ok()) << StatusMessage(result.status);
  EXPECT_NEAR(down.model().ForwardPose(result.joints_rad()).approach_pitch_rad, -M_PI / 2, 1e-12);
}

TEST_F(InverseKinematicsTest, NonFiniteInputIsRefusedWithoutCandidates) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d good(0.0, 0.34, 0.09);
  for (const IkResult& result :
       {Solve({kNan, 0.34, 0.09}, 0), Solve({0.0, kInf, 0.09}, 0), Solve({0.0, 0.34, -kInf}, 0),
        Solve(good, kNan), Solve(good, kInf), Solve(good, 0, JointVector(0, kNan, 0, 0)),
        Solve(good, 0, JointVector(0, 0, 0, -kInf))}) {
    EXPECT_EQ(result.status, IkStatus::kInvalidInput);
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.candidate_count, 0);
  }
}

TEST_F(InverseKinematicsTest, FarTargetIsOutOfReach) {
  EXPECT_EQ(Solve({1.0, 0.0, 0.0}, 0).status, IkStatus::kOutOfReach);
  EXPECT_EQ(Solve({0.01, 0.0, 0.8}, 90).status, IkStatus::kOutOfReach);
}

TEST_F(InverseKinematicsTest, TargetOnTheWaistAxisIsInTheDeadZone) {
  const IkResult result = Solve({0.0005, 0.0, 0.2}, -90);
  EXPECT_EQ(result.status, IkStatus::kInsideDeadZone);
  EXPECT_EQ(result.candidate_count, 0);
}

TEST_F(InverseKinematicsTest, WristAtTheShoulderIsInTheDeadZone) {
  // Pointing down 14 cm above the target puts the wrist centre 2 mm from the shoulder axis,
  // closer than the 21 mm that the 200 and 179 mm links can fold to.
  const IkResult result = Solve({0.002, 0.0, 0.053 - 0.140}, -90);
  EXPECT_EQ(result.status, IkStatus::kInsideDeadZone);
  for (int i = 0; i < result.candidate_count; ++i) {
    EXPECT_EQ(result.candidates[i].verdict, IkStatus::kInsideDeadZone);
  }
}

TEST_F(InverseKinematicsTest, WristNearTheWaistColumnIsInterference) {
  EXPECT_EQ(Solve({0.03, 0.0, 0.2}, -90).status, IkStatus::kInterference);
}

TEST_F(InverseKinematicsTest, WristBelowTheBaseLimitIsInterference) {
  EXPECT_EQ(Solve({0.2, 0.0, -0.3}, 0).status, IkStatus::kInterference);
}

TEST_F(InverseKinematicsTest, TargetNeedingTheShoulderBelowZeroIsAJointLimit) {
  const IkResult result = Solve({0.45, 0.0, -0.1}, 0);
  EXPECT_EQ(result.status, IkStatus::kJointLimit);
  EXPECT_EQ(result.candidates[0].violated_joint, kShoulder);
  EXPECT_LE(result.candidates[0].position_error_m, kExactM);
}

TEST_F(InverseKinematicsTest, CandidatesMissingTheToleranceAreIncorrect) {
  // A tolerance below floating-point rounding makes step 2 refuse every true solution.
  const InverseKinematics strict =
      SolverWith([](config::ArmConfig& c) { c.set_correctness_tolerance_m(1e-300); });
  const IkResult result = strict.Solve(IkTarget{{0.1, 0.31, 0.07}, 0}, JointVector::Zero());
  EXPECT_EQ(result.status, IkStatus::kIncorrect);
  EXPECT_GT(result.candidates[0].position_error_m, 1e-300);
  EXPECT_LT(result.candidates[0].position_error_m, kExactM);
}

TEST_F(InverseKinematicsTest, EveryStatusHasATokenAndAMessage) {
  for (int s = 0; s <= static_cast<int>(IkStatus::kJointLimit); ++s) {
    const auto status = static_cast<IkStatus>(s);
    EXPECT_STRNE(StatusToken(status), "unknown");
    EXPECT_STRNE(StatusMessage(status), "unknown status");
  }
}

TEST_F(InverseKinematicsTest, SmoothnessKeepsTheBranchTheArmIsOn) {
  // With both elbow signs and the reach-back allowed, each admissible branch is chosen when
  // the arm starts on it.
  const InverseKinematics free = SolverWith([](config::ArmConfig& c) {
    c.mutable_shoulder()->set_min_deg(-180);
    c.mutable_elbow()->set_max_deg(150);
    c.mutable_interference()->set_min_wrist_height_m(-2);
  });
  int multi_branch_targets = 0;
  for (const auto& sample : testing::SampleReachableTargets(free.model(), 500, 3)) {
    const IkResult all = free.Solve(sample.target, sample.joints_rad);
    int admissible = 0;
    for (int i = 0; i < all.candidate_count; ++i) {
      if (all.candidates[i].verdict != IkStatus::kOk) continue;
      ++admissible;
      const IkResult from_branch = free.Solve(sample.target, all.candidates[i].joints_rad);
      ASSERT_EQ(from_branch.selected, i);
    }
    if (admissible > 1) ++multi_branch_targets;
  }
  EXPECT_GT(multi_branch_targets, 250);
}

TEST_F(InverseKinematicsTest, WaistWrapMovesTheShortWayWhenTheRangeAllows) {
  const Eigen::Vector3d target(0.34 * std::cos(DegToRad(170)), 0.34 * std::sin(DegToRad(170)),
                               0.09);
  const JointVector from(DegToRad(-170), 0.8, -1.2, 0.4);
  const InverseKinematics wide = SolverWith([](config::ArmConfig& c) {
    c.mutable_waist()->set_min_deg(-270);
    c.mutable_waist()->set_max_deg(270);
  });
  const IkResult short_way = wide.Solve(IkTarget{target, 0}, from);
  ASSERT_TRUE(short_way.ok());
  EXPECT_NEAR(RadToDeg(short_way.joints_rad()[kWaist]), -190, 1e-9);
  const IkResult long_way = Solve(target, 0, from);  // ±180° waist: must swing round
  ASSERT_TRUE(long_way.ok());
  EXPECT_NEAR(RadToDeg(long_way.joints_rad()[kWaist]), 170, 1e-9);
}

}  // namespace
}  // namespace handpick::kinematics
