#include "operator_station/monitor/foxglove/robot_description.h"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include "shared/telemetry/link_transforms.h"
#include "shared/web/markup_escape.h"

namespace handpick::foxglove_bridge {
namespace {

constexpr double kLinkRadiusM = 0.02;
constexpr double kShortestDrawnLinkM = 1e-6;

// URDF's origin element: translation, then fixed-axis roll-pitch-yaw (R = Rz·Ry·Rx).
std::string OriginXml(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Vector3d ypr = pose.rotation().eulerAngles(2, 1, 0);
  return fmt::format(R"(<origin xyz="{:.6f} {:.6f} {:.6f}" rpy="{:.6f} {:.6f} {:.6f}"/>)", t.x(),
                     t.y(), t.z(), ypr[2], ypr[1], ypr[0]);
}

// A cylinder in the child frame from its origin to the parent's origin.
std::string LinkVisualXml(const Eigen::Isometry3d& parent_to_child) {
  const Eigen::Vector3d parent_origin = parent_to_child.inverse().translation();
  const double length_m = parent_origin.norm();
  if (length_m < kShortestDrawnLinkM) return {};
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  placement.translate(parent_origin / 2);
  placement.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), parent_origin));
  return fmt::format(
      "<visual>{}<geometry><cylinder radius=\"{}\" length=\"{:.6f}\"/></geometry>"
      "<material name=\"link\"/></visual>",
      OriginXml(placement), kLinkRadiusM, length_m);
}

std::string FrameName(std::string_view prefix, int index) {
  return fmt::format("{}/{}", prefix, telemetry::LinkFrameName(index));
}

std::string JointXml(std::string_view prefix, int child, const Eigen::Isometry3d& pose) {
  return fmt::format(
      "  <joint name=\"{}/joint{}\" type=\"fixed\"><parent link=\"{}\"/><child link=\"{}\"/>"
      "{}</joint>\n",
      prefix, child, FrameName(prefix, child - 1), FrameName(prefix, child), OriginXml(pose));
}

}  // namespace

std::string RobotDescriptionParameter(std::string_view robot_id) {
  return fmt::format("/{}/robot_description", robot_id);
}

std::string RobotDescriptionUrdf(const kinematics::ArmModel& arm, std::string_view robot_id) {
  const std::string prefix = web::MarkupEscaped(robot_id);
  std::string urdf = fmt::format(
      "<?xml version=\"1.0\"?>\n<robot name=\"{0}\">\n"
      "  <material name=\"link\"><color rgba=\"0.9 0.55 0.1 1\"/></material>\n"
      "  <link name=\"{0}/base\"><visual><geometry><box size=\"0.1 0.1 0.02\"/></geometry>"
      "<material name=\"link\"/></visual></link>\n",
      prefix);
  const kinematics::JointVector zero = kinematics::JointVector::Zero();
  for (int link = 1; link <= kinematics::kJointCount; ++link) {
    const Eigen::Isometry3d pose =
        arm.ForwardFrame(zero, link - 1).inverse() * arm.ForwardFrame(zero, link);
    urdf += fmt::format("  <link name=\"{}\">{}</link>\n", FrameName(prefix, link),
                        LinkVisualXml(pose));
    urdf += JointXml(prefix, link, pose);
  }
  const int gripper = telemetry::kLinkTransformCount;
  urdf += fmt::format("  <link name=\"{}\"/>\n", FrameName(prefix, gripper));
  urdf += JointXml(prefix, gripper, Eigen::Isometry3d::Identity());
  return urdf + "</robot>\n";
}

}  // namespace handpick::foxglove_bridge
