// Table 2 of the seed (Chen et al., §2.6) as an oracle for forward kinematics and for the
// four-step selection.
//
// Two printed angles contradict the seed's own equations and are corrected here:
//  - row A, optimized θ4: printed −37.9°, but Eq. (22) gives θ4 = |θ3| − θ2 = 70.3 − 32.4 =
//    +37.9°, and only +37.9° makes FK (Eq. 1) hit the row's target (−37.9° misses by ~0.2 m);
//  - row E, "random" θ4: printed 116.4°, but the horizontal gripper of every other row needs
//    θ2 + θ3 + θ4 = 0, i.e. θ4 = 18.5 − 134.8 = −116.3°, and only then does FK hit the target.
// The table's angles are rounded to 0.1° and its targets to 1 cm, so FK of a row lands within
// a few millimetres of the printed target, and our IK reproduces the optimized angles to
// about the printed precision.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "shared/kinematics/inverse_kinematics.h"
#include "tests/shared/kinematics/reachable_targets.h"

namespace handpick::kinematics {
namespace {

struct TableRow {
  const char* point;
  Eigen::Vector3d target_m;
  JointVector random_deg;     // "randomly selected solution"
  JointVector optimized_deg;  // "optimized solution"
};

const std::array<TableRow, 5>& SeedTableTwo() {
  static const std::array<TableRow, 5> rows = {{
      {"A", {-0.45, 0.01, 0.05}, {178.7, -33.5, 70.3, -36.8}, {178.7, 32.4, -70.3, +37.9}},
      {"B", {-0.35, 0.23, 0.25}, {146.7, 59.5, -51.6, -7.9}, {146.7, 59.5, -51.6, -7.9}},
      {"C", {0.01, 0.37, 0.35}, {88.5, 45.1, 15.1, -60.2}, {88.5, 59.4, -15.1, -44.3}},
      {"D", {0.28, 0.28, 0.25}, {45.0, 7.9, 63.2, -71.1}, {45.0, 67.2, -63.2, -4.0}},
      {"E", {0.25, 0.01, 0.15}, {2.3, -18.5, 134.8, -116.3}, {2.3, 101.2, -134.8, 33.7}},
  }};
  return rows;
}

JointVector ToRad(const JointVector& deg) { return deg.unaryExpr(&DegToRad); }
JointVector ToDeg(const JointVector& rad) { return rad.unaryExpr(&RadToDeg); }

// FK error allowed from rounding the printed angles (0.05° over ~0.5 m of arm) and targets.
constexpr double kPrintedPrecisionM = 0.005;
// IK of the printed target may differ from the printed optimized angles by their rounding.
constexpr double kPrintedAngleDeg = 0.2;

class TableTwoTest : public ::testing::TestWithParam<int> {
 protected:
  const TableRow& row() const { return SeedTableTwo()[GetParam()]; }
  ArmModel arm_ = testing::DefaultArm();
};

TEST_P(TableTwoTest, RandomRowReachesTheTarget) {
  const Eigen::Vector3d reached = arm_.ForwardPosition(ToRad(row().random_deg));
  EXPECT_LT((reached - row().target_m).norm(), kPrintedPrecisionM)
      << "point " << row().point << " reached " << reached.transpose();
}

TEST_P(TableTwoTest, OptimizedRowReachesTheTargetHorizontally) {
  const ArmPose pose = arm_.ForwardPose(ToRad(row().optimized_deg));
  EXPECT_LT((pose.position_m - row().target_m).norm(), kPrintedPrecisionM)
      << "point " << row().point << " reached " << pose.position_m.transpose();
  EXPECT_NEAR(RadToDeg(pose.approach_pitch_rad), 0, kPrintedAngleDeg);
}

TEST_P(TableTwoTest, SelectionPicksTheOptimizedRowFromZeroMode) {
  const InverseKinematics ik(arm_);
  const IkResult result = ik.Solve(IkTarget{row().target_m, 0.0}, JointVector::Zero());
  ASSERT_TRUE(result.ok()) << "point " << row().point << ": " << StatusMessage(result.status);
  const JointVector solved_deg = ToDeg(result.joints_rad());
  for (int i = 0; i < kJointCount; ++i) {
    EXPECT_NEAR(solved_deg[i], row().optimized_deg[i], kPrintedAngleDeg)
        << "point " << row().point << " joint " << JointName(i) << ": solved "
        << solved_deg.transpose();
  }
  EXPECT_LE(result.position_error_m(), 1e-9);
}

// The rows whose random solution differs from the optimized one (the others print one).
class TableTwoTwoSolutionTest : public TableTwoTest {};

TEST_P(TableTwoTwoSolutionTest, RandomRowIsAmongTheRejectedCandidates) {
  const IkResult result =
      InverseKinematics(arm_).Solve(IkTarget{row().target_m, 0.0}, JointVector::Zero());
  bool found = false;
  for (int i = 0; i < result.candidate_count; ++i) {
    const IkCandidate& candidate = result.candidates[i];
    if ((ToDeg(candidate.joints_rad) - row().random_deg).cwiseAbs().maxCoeff() < kPrintedAngleDeg) {
      found = true;
      EXPECT_NE(i, result.selected);
      EXPECT_EQ(candidate.verdict, IkStatus::kJointLimit);
    }
  }
  EXPECT_TRUE(found) << "point " << row().point << ": the random solution is not a candidate";
}

TEST(TableTwoMisprintTest, PrintedAnglesOfRowsAAndEMissTheTarget) {
  const ArmModel arm = testing::DefaultArm();
  const JointVector printed_a_optimized(178.7, 32.4, -70.3, -37.9);
  const JointVector printed_e_random(2.3, -18.5, 134.8, 116.4);
  EXPECT_GT((arm.ForwardPosition(ToRad(printed_a_optimized)) - SeedTableTwo()[0].target_m).norm(),
            0.1);
  EXPECT_GT((arm.ForwardPosition(ToRad(printed_e_random)) - SeedTableTwo()[4].target_m).norm(),
            0.1);
}

std::string RowName(const ::testing::TestParamInfo<int>& info) {
  return std::string("Point") + SeedTableTwo()[info.param].point;
}

std::vector<int> RowsWithTwoSolutions() {
  std::vector<int> rows;
  for (int i = 0; i < 5; ++i) {
    if (!SeedTableTwo()[i].random_deg.isApprox(SeedTableTwo()[i].optimized_deg)) rows.push_back(i);
  }
  return rows;
}

INSTANTIATE_TEST_SUITE_P(SeedRows, TableTwoTest, ::testing::Range(0, 5), RowName);
INSTANTIATE_TEST_SUITE_P(SeedRows, TableTwoTwoSolutionTest,
                         ::testing::ValuesIn(RowsWithTwoSolutions()), RowName);

}  // namespace
}  // namespace handpick::kinematics
