// Continuity of the selected solution along straight paths through the picking workspace
// (the seed's sector-ring cylinder, §2.8.1), solved step by step from the previous solution
// as the control loop does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shared/kinematics/inverse_kinematics.h"
#include "tests/shared/kinematics/reachable_targets.h"

namespace handpick::kinematics {
namespace {

// The mapped workspace: radius 0.24–0.44 m, waist 30°–150°, height −0.09–0.27 m.
constexpr double kMinRadiusM = 0.24, kMaxRadiusM = 0.44;
constexpr double kMinWaistDeg = 30, kMaxWaistDeg = 150;
constexpr double kMinHeightM = -0.09, kMaxHeightM = 0.27;
constexpr double kStepM = 0.001;
// A 1 mm step moves no joint more than this on one branch (the worst case near the elbow
// limit is about 0.4°).
constexpr double kMaxJointStepDeg = 3.0;

Eigen::Vector3d RandomWorkspacePoint(std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double radius = kMinRadiusM + (kMaxRadiusM - kMinRadiusM) * unit(random);
  const double waist = DegToRad(kMinWaistDeg + (kMaxWaistDeg - kMinWaistDeg) * unit(random));
  const double height = kMinHeightM + (kMaxHeightM - kMinHeightM) * unit(random);
  return {radius * std::cos(waist), radius * std::sin(waist), height};
}

// Counts of what happened along the paths.
struct PathStats {
  int steps = 0;
  int unreachable = 0;
  int branch_changes = 0;
  double max_step_deg = 0;
};

class IkContinuityTest : public ::testing::Test {
 protected:
  // Walks from `from` to `to` in 1 mm steps; fails on a jump that stays on one branch.
  void Walk(const Eigen::Vector3d& from, const Eigen::Vector3d& to, PathStats& stats) {
    const int steps = static_cast<int>(std::ceil((to - from).norm() / kStepM));
    IkResult previous = ik_.Solve(IkTarget{from, 0}, JointVector::Zero());
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector3d p = from + (to - from) * (static_cast<double>(k) / steps);
      const JointVector start = previous.ok() ? previous.joints_rad() : JointVector::Zero();
      const IkResult next = ik_.Solve(IkTarget{p, 0}, start);
      ++stats.steps;
      if (!next.ok()) ++stats.unreachable;
      if (previous.ok() && next.ok()) Compare(previous, next, p, stats);
      previous = next;
    }
  }

  static void Compare(const IkResult& before, const IkResult& after, const Eigen::Vector3d& p,
                      PathStats& stats) {
    const IkCandidate& a = before.candidates[before.selected];
    const IkCandidate& b = after.candidates[after.selected];
    if (a.facing != b.facing || a.elbow != b.elbow) {
      ++stats.branch_changes;
      return;
    }
    const double jump_deg = RadToDeg((b.joints_rad - a.joints_rad).cwiseAbs().maxCoeff());
    stats.max_step_deg = std::max(stats.max_step_deg, jump_deg);
    EXPECT_LE(jump_deg, kMaxJointStepDeg)
        << "at " << p.transpose() << " from " << a.joints_rad.transpose() << " to "
        << b.joints_rad.transpose();
  }

  InverseKinematics ik_{testing::DefaultArm()};
};

TEST_F(IkContinuityTest, StraightPathsThroughTheWorkspaceMoveJointsSmoothly) {
  std::mt19937 random(11);
  PathStats stats;
  for (int path = 0; path < 200 && !HasFailure(); ++path) {
    Walk(RandomWorkspacePoint(random), RandomWorkspacePoint(random), stats);
  }
  RecordProperty("steps", stats.steps);
  RecordProperty("unreachable", stats.unreachable);
  RecordProperty("branch_changes", stats.branch_changes);
  // Paths are chords, so some dip inside 0.24 m where a horizontal gripper cannot go; the
  // workspace itself is reachable almost everywhere.
  EXPECT_GT(stats.steps, 20000);
  EXPECT_LT(stats.unreachable, stats.steps / 10);
  EXPECT_GT(stats.max_step_deg, 0.01);  // the joints did move
}

TEST_F(IkContinuityTest, RadialPathsInsideTheRingStayOnOneBranch) {
  PathStats stats;
  for (double waist_deg = kMinWaistDeg; waist_deg <= kMaxWaistDeg; waist_deg += 10) {
    for (double height = kMinHeightM; height <= kMaxHeightM; height += 0.04) {
      const double c = std::cos(DegToRad(waist_deg)), s = std::sin(DegToRad(waist_deg));
      Walk({0.245 * c, 0.245 * s, height}, {kMaxRadiusM * c, kMaxRadiusM * s, height}, stats);
    }
  }
  EXPECT_EQ(stats.unreachable, 0);
  EXPECT_EQ(stats.branch_changes, 0);
}

}  // namespace
}  // namespace handpick::kinematics
