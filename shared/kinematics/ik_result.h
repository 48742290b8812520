// What an inverse-kinematics solve returns: the selected joints or why there are none, plus
// every candidate branch with the selection step that rejected it (fixed size, no allocation).
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>

#include "shared/kinematics/joint_vector.h"

namespace handpick::kinematics {

// Outcome of a solve, and the verdict on one candidate. The rejection values are ordered by
// how far a candidate got through the selection, so a failed solve reports the furthest one.
enum class IkStatus : int {
  kOk = 0,          // solved (for a candidate: admissible)
  kInvalidInput,    // NaN or infinite target, pitch or current joints
  kOutOfReach,      // the wrist centre is farther from the shoulder than the links reach
  kInsideDeadZone,  // too close to the shoulder to fold, or on the waist axis (seed's t_pi)
  kInterference,    // step 1: the wrist centre would hit the waist column or the base
  kIncorrect,       // step 2: forward kinematics of the candidate misses the target
  kJointLimit,      // step 3: a joint is outside its configured limits
};

// Stable token for scripts and logs, e.g. "out_of_reach".
const char* StatusToken(IkStatus status);

// One plain sentence saying what the status means and what to do about it.
const char* StatusMessage(IkStatus status);

// Which way the arm plane faces the target: the waist at atan2(py, px) or that + π (the arm
// then reaches back over the waist axis, θ2 > 90°).
enum class Facing : int { kFront = 0, kBack = 1 };

// Sign of the elbow angle θ3: the seed's admissible one (≤ 0) or its mirror.
enum class Elbow : int { kNegative = 0, kPositive = 1 };

// The target of a solve: gripper point and approach pitch θ234 (0 = horizontal).
struct IkTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // base frame
  double approach_pitch_rad = 0;
};

// One branch of the closed-form solution and what the selection made of it.
struct IkCandidate {
  static constexpr double kNotEvaluated = std::numeric_limits<double>::quiet_NaN();

  Facing facing = Facing::kFront;
  Elbow elbow = Elbow::kNegative;
  IkStatus verdict = IkStatus::kOutOfReach;                       // kOk = admissible
  JointVector joints_rad = JointVector::Constant(kNotEvaluated);  // NaN when the branch has none
  double position_error_m = kNotEvaluated;                        // FK miss, once step 2 ran
  double motion_cost = kNotEvaluated;  // Σ w·Δθ² in rad², once step 4 ran
  int violated_joint = -1;             // JointIndex refused by step 3, else -1
};

// Selected solution (expected-style: check ok() first) and every candidate for diagnostics.
struct IkResult {
  static constexpr int kMaxCandidates = 4;  // 2 facings × 2 elbows

  IkStatus status = IkStatus::kInvalidInput;
  int selected = -1;  // index into candidates when ok()
  int candidate_count = 0;
  std::array<IkCandidate, kMaxCandidates> candidates{};

  bool ok() const { return status == IkStatus::kOk; }
  // The selected joint angles; only meaningful when ok().
  const JointVector& joints_rad() const {
    return candidates[selected < 0 ? 0 : selected].joints_rad;
  }
  // FK miss of the selected solution, metres; only meaningful when ok().
  double position_error_m() const {
    return candidates[selected < 0 ? 0 : selected].position_error_m;
  }
};

}  // namespace handpick::kinematics
