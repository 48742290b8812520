// Closed-form inverse kinematics of the positioning arm (seed §2.4) with the seed's four-step
// selection (§2.5): enumerate every branch, then refuse by interference, correctness and
// joint limits, and pick the admissible one with the least weighted motion from the current
// joints. Allocation-free and exception-free: safe to call from the control loop.
#pragma once

#include <Eigen/Core>

#include "shared/kinematics/arm_model.h"
#include "shared/kinematics/ik_result.h"
#include "shared/kinematics/joint_vector.h"

namespace handpick::kinematics {

class InverseKinematics {
 public:
  explicit InverseKinematics(const ArmModel& model) : model_(model) {}

  const ArmModel& model() const { return model_; }

  // Solves for `target` starting from the arm's current joints `current_rad` (the smoothness
  // reference; the waist's wrap is resolved toward it). Never throws, never allocates.
  IkResult Solve(const IkTarget& target, const JointVector& current_rad) const;

  // Same, with the configured default approach pitch.
  IkResult Solve(const Eigen::Vector3d& position_m, const JointVector& current_rad) const {
    return Solve(IkTarget{position_m, model_.default_approach_pitch_rad()}, current_rad);
  }

 private:
  // The wrist centre of one facing in the arm plane, relative to the shoulder axis.
  struct PlaneWrist {
    double waist_rad;  // waist angle that turns the arm plane this way
    double forward_m;  // along the plane's x1 axis
    double up_m;       // along the base z axis
  };

  // What both facings share: the target's distance from the waist axis, its azimuth and the
  // gripper link's offset from the wrist centre at the target's pitch.
  struct TargetGeometry {
    double radius_m;
    double azimuth_rad;
    double wrist_offset_forward_m;
    double wrist_offset_up_m;
  };

  TargetGeometry Describe(const IkTarget& target) const;
  PlaneWrist WristInPlane(Facing facing, const IkTarget& target,
                          const TargetGeometry& geometry) const;
  // Adds the two elbow candidates of one facing, with their geometry and interference verdicts.
  void AddFacing(Facing facing, const IkTarget& target, const TargetGeometry& geometry,
                 const JointVector& current_rad, IkResult& result) const;
  // The joints of one branch, each wrapped toward the current joints inside its limits.
  JointVector BranchJoints(const PlaneWrist& wrist, double cos_elbow, Elbow elbow, double pitch_rad,
                           const JointVector& current_rad) const;
  // Steps 2–4 for a candidate that passed the geometry and step 1.
  void Judge(const IkTarget& target, const JointVector& current_rad, IkCandidate& candidate) const;
  // Picks the admissible candidate of least motion, or the furthest rejection as the status.
  static void Select(IkResult& result);

  ArmModel model_;
};

}  // namespace handpick::kinematics
