#include "tests/shared/kinematics/reachable_targets.h"

#include <random>

#include "shared/config/config_loader.h"

namespace handpick::kinematics::testing {
namespace {

// True when `joints_rad` puts the wrist and gripper where the solver may go.
bool Admissible(const ArmModel& model, const JointVector& joints_rad) {
  const Eigen::Vector3d wrist = model.ForwardPosition(joints_rad, kJointCount - 1);
  const Eigen::Vector3d tip = model.ForwardPosition(joints_rad);
  const InterferenceLimits& limits = model.interference();
  return limits.Admits(wrist.head<2>().norm(), wrist.z()) &&
         tip.head<2>().norm() >= limits.waist_singularity_radius_m;
}

}  // namespace

std::vector<ReachableSample> SampleReachableTargets(const ArmModel& model, int count,
                                                    std::uint32_t seed) {
  std::mt19937 random(seed);
  std::vector<ReachableSample> samples;
  samples.reserve(count);
  while (static_cast<int>(samples.size()) < count) {
    JointVector joints;
    for (int i = 0; i < kJointCount; ++i) {
      const JointModel& joint = model.joint(i);
      joints[i] = std::uniform_real_distribution<double>(joint.min_rad, joint.max_rad)(random);
    }
    if (!Admissible(model, joints)) continue;
    const ArmPose pose = model.ForwardPose(joints);
    samples.push_back({joints, IkTarget{pose.position_m, pose.approach_pitch_rad}});
  }
  return samples;
}

ArmModel DefaultArm() { return ArmModel::FromConfig(config::LoadRobotConfig(std::nullopt).arm()); }

}  // namespace handpick::kinematics::testing
