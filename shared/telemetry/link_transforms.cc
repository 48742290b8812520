#include "shared/telemetry/link_transforms.h"

#include <array>
#include <string>

namespace handpick::telemetry {
namespace {

constexpr std::int64_t kNanosPerSecond = 1'000'000'000;
constexpr std::array<std::string_view, kLinkTransformCount + 1> kFrameNames = {
    "base", "link1", "link2", "link3", "link4", "gripper"};

void AssignFrameId(std::string_view prefix, int index, std::string* out) {
  out->assign(prefix);
  out->append(kFrameNames[static_cast<std::size_t>(index)]);
}

void FillOne(const Eigen::Isometry3d& parent_to_child, std::int64_t time_ns,
             std::string_view prefix, int child_index, foxglove::FrameTransform* out) {
  out->mutable_timestamp()->set_seconds(time_ns / kNanosPerSecond);
  out->mutable_timestamp()->set_nanos(static_cast<std::int32_t>(time_ns % kNanosPerSecond));
  AssignFrameId(prefix, child_index - 1, out->mutable_parent_frame_id());
  AssignFrameId(prefix, child_index, out->mutable_child_frame_id());
  const Eigen::Vector3d& t = parent_to_child.translation();
  out->mutable_translation()->set_x(t.x());
  out->mutable_translation()->set_y(t.y());
  out->mutable_translation()->set_z(t.z());
  const Eigen::Quaterniond q(parent_to_child.rotation());
  out->mutable_rotation()->set_x(q.x());
  out->mutable_rotation()->set_y(q.y());
  out->mutable_rotation()->set_z(q.z());
  out->mutable_rotation()->set_w(q.w());
}

}  // namespace

std::string_view LinkFrameName(int index) {
  if (index < 0 || index > kLinkTransformCount) return "unknown";
  return kFrameNames[static_cast<std::size_t>(index)];
}

kinematics::JointVector JointAnglesOf(const handpick_JointState& state) {
  kinematics::JointVector joints;
  for (int i = 0; i < kinematics::kJointCount; ++i) joints[i] = state.joints[i].position_rad;
  return joints;
}

void FillLinkTransforms(const kinematics::ArmModel& arm, const kinematics::JointVector& joints_rad,
                        std::int64_t time_ns, std::string_view frame_prefix,
                        foxglove::FrameTransforms* out) {
  auto* transforms = out->mutable_transforms();
  while (transforms->size() > kLinkTransformCount) transforms->RemoveLast();
  while (transforms->size() < kLinkTransformCount) transforms->Add();
  Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();
  for (int link = 1; link <= kinematics::kJointCount; ++link) {
    // Each link's own D-H transform, so the chain composes back to ForwardFrame.
    const Eigen::Isometry3d child = arm.ForwardFrame(joints_rad, link);
    FillOne(parent.inverse() * child, time_ns, frame_prefix, link, transforms->Mutable(link - 1));
    parent = child;
  }
  FillOne(Eigen::Isometry3d::Identity(), time_ns, frame_prefix, kLinkTransformCount,
          transforms->Mutable(kLinkTransformCount - 1));
}

foxglove::FrameTransforms LinkTransforms(const kinematics::ArmModel& arm,
                                         const kinematics::JointVector& joints_rad,
                                         std::int64_t time_ns, std::string_view frame_prefix) {
  foxglove::FrameTransforms out;
  FillLinkTransforms(arm, joints_rad, time_ns, frame_prefix, &out);
  return out;
}

}  // namespace handpick::telemetry
