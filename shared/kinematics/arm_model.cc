#include "shared/kinematics/arm_model.h"

#include <cmath>

#include "shared/config/config_loader.h"
#include "shared/kinematics/arm_config_validation.h"

namespace handpick::kinematics {
namespace {

JointModel MakeJoint(const config::RevoluteJointConfig& joint) {
  JointModel model;
  model.d_m = joint.d_m();
  model.a_m = joint.a_m();
  model.alpha_rad = DegToRad(joint.alpha_deg());
  model.cos_alpha = std::cos(model.alpha_rad);
  model.sin_alpha = std::sin(model.alpha_rad);
  model.min_rad = DegToRad(joint.min_deg());
  model.max_rad = DegToRad(joint.max_deg());
  model.motion_weight = joint.motion_weight();
  return model;
}

}  // namespace

ArmModel ArmModel::FromConfig(const config::ArmConfig& config) {
  std::vector<config::ConfigIssue> issues = ValidateArmConfig(config);
  if (!issues.empty()) throw config::ConfigError(std::move(issues));
  ArmModel model;
  model.joints_ = {MakeJoint(config.waist()), MakeJoint(config.shoulder()),
                   MakeJoint(config.elbow()), MakeJoint(config.wrist_pitch())};
  const config::InterferenceConfig& interference = config.interference();
  model.interference_ = {interference.min_wrist_radius_m(), interference.min_wrist_height_m(),
                         interference.waist_singularity_radius_m()};
  model.default_approach_pitch_rad_ = DegToRad(config.default_approach_pitch_deg());
  model.correctness_tolerance_m_ = config.correctness_tolerance_m();
  return model;
}

Eigen::Isometry3d ArmModel::ForwardFrame(const JointVector& joints_rad, int frame_count) const {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  for (int i = 0; i < frame_count && i < kJointCount; ++i) {
    const JointModel& link = joints_[i];
    const double c = std::cos(joints_rad[i]);
    const double s = std::sin(joints_rad[i]);
    // Origin of frame i+1 in frame i: Rz(θ)·(a, 0, d).
    position += rotation * Eigen::Vector3d(link.a_m * c, link.a_m * s, link.d_m);
    Eigen::Matrix3d link_rotation;                                // Rz(θ)·Rx(α)
    link_rotation << c, -s * link.cos_alpha, s * link.sin_alpha,  //
        s, c * link.cos_alpha, -c * link.sin_alpha,               //
        0, link.sin_alpha, link.cos_alpha;
    rotation = rotation * link_rotation;
  }
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = rotation;
  frame.translation() = position;
  return frame;
}

Eigen::Vector3d ArmModel::ForwardPosition(const JointVector& joints_rad, int frame_count) const {
  // Eq. (1): the validated structure (waist alpha 90°, a planar chain after it) reduces the
  // D-H product to planar sums, two to three times cheaper than the matrix product.
  const JointModel& waist = joints_[kWaist];
  if (frame_count <= 0) return Eigen::Vector3d::Zero();
  double reach_m = waist.a_m;  // along x1, from the waist axis
  double height_m = waist.d_m;
  double plane_angle = 0;  // θ2 + … + θi
  for (int i = 1; i < frame_count && i < kJointCount; ++i) {
    plane_angle += joints_rad[i];
    reach_m += joints_[i].a_m * std::cos(plane_angle);
    height_m += joints_[i].a_m * std::sin(plane_angle);
  }
  return {reach_m * std::cos(joints_rad[kWaist]), reach_m * std::sin(joints_rad[kWaist]), height_m};
}

ArmPose ArmModel::ForwardPose(const JointVector& joints_rad) const {
  const double pitch = joints_rad[kShoulder] + joints_rad[kElbow] + joints_rad[kWristPitch];
  return {ForwardPosition(joints_rad), std::remainder(pitch, 2.0 * std::numbers::pi)};
}

bool ArmModel::WithinJointLimits(const JointVector& joints_rad, int* violated_joint) const {
  for (int i = 0; i < kJointCount; ++i) {
    if (!WithinLimits(joints_rad[i], joints_[i].min_rad, joints_[i].max_rad)) {
      if (violated_joint != nullptr) *violated_joint = i;
      return false;
    }
  }
  return true;
}

}  // namespace handpick::kinematics
