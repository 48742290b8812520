// The positioning arm as the kinematics needs it: standard D-H links, joint limits, motion
// weights and interference limits, built once from config::ArmConfig; forward kinematics.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "handpick/config/arm.pb.h"
#include "shared/kinematics/joint_vector.h"

namespace handpick::kinematics {

// One revolute joint: its standard D-H link T = Rz(θ)·Tz(d)·Tx(a)·Rx(α) and its limits.
struct JointModel {
  double d_m = 0;
  double a_m = 0;
  double alpha_rad = 0;
  double cos_alpha = 1;  // cached for forward kinematics
  double sin_alpha = 0;  // cached for forward kinematics
  double min_rad = 0;
  double max_rad = 0;
  double motion_weight = 1;  // weight of this joint's squared motion in the smoothness cost
};

// Mechanical interference limits on the wrist centre (frame 3 origin, the wrist pitch axis).
struct InterferenceLimits {
  double min_wrist_radius_m = 0;          // horizontal distance from the waist axis
  double min_wrist_height_m = 0;          // height in the base frame
  double waist_singularity_radius_m = 0;  // targets nearer the waist axis are refused

  // True when a wrist centre at this radius and height hits nothing.
  bool Admits(double wrist_radius_m, double wrist_height_m) const {
    return wrist_radius_m >= min_wrist_radius_m && wrist_height_m >= min_wrist_height_m;
  }
};

// Where forward kinematics puts the gripper point (frame 4 origin) and how it points.
struct ArmPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // base frame
  double approach_pitch_rad = 0;  // θ2+θ3+θ4 wrapped to (-π, π]; 0 = horizontal, + = up
};

// Immutable arm description; cheap to copy, no allocation after construction.
class ArmModel {
 public:
  // Builds the model from a bounds-checked config. Throws config::ConfigError listing every
  // issue of ValidateArmConfig (start-up only).
  static ArmModel FromConfig(const config::ArmConfig& config);

  const JointModel& joint(int index) const { return joints_[index]; }
  const InterferenceLimits& interference() const { return interference_; }
  double default_approach_pitch_rad() const { return default_approach_pitch_rad_; }
  double correctness_tolerance_m() const { return correctness_tolerance_m_; }

  // Homogeneous transform of frame `frame_count` (0 = base … 4 = gripper point) in the base
  // frame, the product of the first `frame_count` D-H links (Eq. 1 for frame_count = 4).
  Eigen::Isometry3d ForwardFrame(const JointVector& joints_rad,
                                 int frame_count = kJointCount) const;

  // Origin of frame `frame_count` in the base frame (4 = gripper point, 3 = wrist centre),
  // evaluated as Eq. (1)'s planar sums; equal to ForwardFrame's translation for every valid
  // config (the validator guarantees the structure).
  Eigen::Vector3d ForwardPosition(const JointVector& joints_rad,
                                  int frame_count = kJointCount) const;

  // Gripper point and approach pitch for `joints_rad`.
  ArmPose ForwardPose(const JointVector& joints_rad) const;

  // True when every joint is inside its configured limits (with kLimitSlackRad); otherwise
  // `violated_joint` (if given) receives the first offending JointIndex.
  bool WithinJointLimits(const JointVector& joints_rad, int* violated_joint = nullptr) const;

 private:
  ArmModel() = default;

  std::array<JointModel, kJointCount> joints_{};
  InterferenceLimits interference_{};
  double default_approach_pitch_rad_ = 0;
  double correctness_tolerance_m_ = 1e-9;
};

}  // namespace handpick::kinematics
