#include "shared/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

namespace handpick::kinematics {
namespace {

// |cos θ3| may exceed 1 by rounding on the reach boundary; up to this it is clamped, and the
// correctness step decides.
constexpr double kReachSlack = 1e-12;

bool AllFinite(const IkTarget& target, const JointVector& current_rad) {
  return target.position_m.allFinite() && std::isfinite(target.approach_pitch_rad) &&
         current_rad.allFinite();
}

// kOk when the two-link triangle closes, else which side of the workspace the wrist is on.
IkStatus TriangleVerdict(double cos_elbow) {
  if (cos_elbow > 1.0 + kReachSlack) return IkStatus::kOutOfReach;
  if (cos_elbow < -1.0 - kReachSlack) return IkStatus::kInsideDeadZone;
  return IkStatus::kOk;
}

}  // namespace

IkResult InverseKinematics::Solve(const IkTarget& target, const JointVector& current_rad) const {
  IkResult result;
  if (!AllFinite(target, current_rad)) {
    result.status = IkStatus::kInvalidInput;
    return result;
  }
  const TargetGeometry geometry = Describe(target);
  if (geometry.radius_m < model_.interference().waist_singularity_radius_m) {
    result.status = IkStatus::kInsideDeadZone;
    return result;
  }
  AddFacing(Facing::kFront, target, geometry, current_rad, result);
  AddFacing(Facing::kBack, target, geometry, current_rad, result);
  for (int i = 0; i < result.candidate_count; ++i) {
    IkCandidate& candidate = result.candidates[i];
    if (candidate.verdict == IkStatus::kOk) Judge(target, current_rad, candidate);
  }
  Select(result);
  return result;
}

InverseKinematics::TargetGeometry InverseKinematics::Describe(const IkTarget& target) const {
  const Eigen::Vector3d& p = target.position_m;
  const double wrist_length_m = model_.joint(kWristPitch).a_m;
  return {std::hypot(p.x(), p.y()), std::atan2(p.y(), p.x()),
          wrist_length_m * std::cos(target.approach_pitch_rad),
          wrist_length_m * std::sin(target.approach_pitch_rad)};
}

InverseKinematics::PlaneWrist InverseKinematics::WristInPlane(
    Facing facing, const IkTarget& target, const TargetGeometry& geometry) const {
  // Facing back turns the plane by π: the target then lies at -radius along x1 (Eq. 6, i = ±1).
  const bool front = facing == Facing::kFront;
  const JointModel& waist = model_.joint(kWaist);
  PlaneWrist wrist;
  wrist.waist_rad = front ? geometry.azimuth_rad : geometry.azimuth_rad + std::numbers::pi;
  wrist.forward_m = (front ? geometry.radius_m : -geometry.radius_m) - waist.a_m -
                    geometry.wrist_offset_forward_m;
  wrist.up_m = target.position_m.z() - waist.d_m - geometry.wrist_offset_up_m;
  return wrist;
}

void InverseKinematics::AddFacing(Facing facing, const IkTarget& target,
                                  const TargetGeometry& geometry, const JointVector& current_rad,
                                  IkResult& result) const {
  const PlaneWrist wrist = WristInPlane(facing, target, geometry);
  const double upper_m = model_.joint(kShoulder).a_m;
  const double fore_m = model_.joint(kElbow).a_m;
  // Law of cosines on shoulder–elbow–wrist (Eq. 11).
  const double cos_elbow = (wrist.forward_m * wrist.forward_m + wrist.up_m * wrist.up_m -
                            upper_m * upper_m - fore_m * fore_m) /
                           (2.0 * upper_m * fore_m);
  IkStatus verdict = TriangleVerdict(cos_elbow);
  const double wrist_radius_m = std::abs(model_.joint(kWaist).a_m + wrist.forward_m);
  const double wrist_height_m = model_.joint(kWaist).d_m + wrist.up_m;
  if (verdict == IkStatus::kOk && !model_.interference().Admits(wrist_radius_m, wrist_height_m)) {
    verdict = IkStatus::kInterference;  // step 1
  }
  for (const Elbow elbow : {Elbow::kNegative, Elbow::kPositive}) {
    IkCandidate& candidate = result.candidates[result.candidate_count++];
    candidate = IkCandidate{};
    candidate.facing = facing;
    candidate.elbow = elbow;
    candidate.verdict = verdict;
    if (TriangleVerdict(cos_elbow) == IkStatus::kOk) {
      candidate.joints_rad =
          BranchJoints(wrist, cos_elbow, elbow, target.approach_pitch_rad, current_rad);
    }
  }
}

JointVector InverseKinematics::BranchJoints(const PlaneWrist& wrist, double cos_elbow, Elbow elbow,
                                            double pitch_rad,
                                            const JointVector& current_rad) const {
  const double c3 = std::clamp(cos_elbow, -1.0, 1.0);
  const double magnitude = std::sqrt(1.0 - c3 * c3);
  const double s3 = elbow == Elbow::kNegative ? -magnitude : magnitude;  // Eq. 12
  const double upper_m = model_.joint(kShoulder).a_m;
  const double fore_m = model_.joint(kElbow).a_m;
  // Eqs. 15–16 (their common positive denominator cancels in atan2).
  const double k1 = upper_m + fore_m * c3;
  const double k2 = fore_m * s3;
  JointVector joints;
  joints[kWaist] = wrist.waist_rad;
  joints[kShoulder] =
      std::atan2(k1 * wrist.up_m - k2 * wrist.forward_m, k1 * wrist.forward_m + k2 * wrist.up_m);
  joints[kElbow] = std::atan2(s3, c3);
  joints[kWristPitch] = pitch_rad - joints[kShoulder] - joints[kElbow];  // θ4 = θ234 − θ2 − θ3
  for (int i = 0; i < kJointCount; ++i) {
    const JointModel& joint = model_.joint(i);
    joints[i] = WrapNearest(joints[i], current_rad[i], joint.min_rad, joint.max_rad);
  }
  return joints;
}

void InverseKinematics::Judge(const IkTarget& target, const JointVector& current_rad,
                              IkCandidate& candidate) const {
  candidate.position_error_m =
      (model_.ForwardPosition(candidate.joints_rad) - target.position_m).norm();
  if (!(candidate.position_error_m <= model_.correctness_tolerance_m())) {
    candidate.verdict = IkStatus::kIncorrect;  // step 2
    return;
  }
  if (!model_.WithinJointLimits(candidate.joints_rad, &candidate.violated_joint)) {
    candidate.verdict = IkStatus::kJointLimit;  // step 3
    return;
  }
  double cost = 0;  // step 4
  for (int i = 0; i < kJointCount; ++i) {
    const double motion = candidate.joints_rad[i] - current_rad[i];
    cost += model_.joint(i).motion_weight * motion * motion;
  }
  candidate.motion_cost = cost;
}

void InverseKinematics::Select(IkResult& result) {
  IkStatus furthest = IkStatus::kOutOfReach;
  for (int i = 0; i < result.candidate_count; ++i) {
    const IkCandidate& candidate = result.candidates[i];
    if (candidate.verdict == IkStatus::kOk) {
      if (result.selected < 0 ||
          candidate.motion_cost < result.candidates[result.selected].motion_cost) {
        result.selected = i;
      }
    } else {
      furthest = std::max(furthest, candidate.verdict);
    }
  }
  result.status = result.selected >= 0 ? IkStatus::kOk : furthest;
}

}  // namespace handpick::kinematics
