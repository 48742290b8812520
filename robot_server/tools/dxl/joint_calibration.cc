#include "robot_server/tools/dxl/joint_calibration.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handpick::dxl_tool {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

kinematics::JointVector Radians(const std::array<double, hardware::kJointCount>& degrees) {
  kinematics::JointVector joints;
  for (std::size_t i = 0; i < degrees.size(); ++i)
    joints[static_cast<int>(i)] = degrees[i] * kRadPerDeg;
  return joints;
}

}  // namespace

std::string ZeroPoseDescription() {
  return "ZERO pose (all D-H joint angles 0): the arm stretched out horizontally in its forward "
         "direction — waist at its zero heading, upper arm horizontal, forearm and hand in a "
         "straight line with it";
}

std::string CheckPoseDescription() {
  return "CHECK pose (waist 90°, shoulder 90°, elbow -90°, wrist pitch -90°): waist a quarter "
         "turn counter-clockwise seen from above, upper arm straight up, forearm horizontal "
         "pointing away from the waist axis, hand pointing straight down";
}

std::optional<JointCalibration> CalibrateJoint(const dxl::ServoModel& model,
                                               const kinematics::JointModel& limits,
                                               double check_pose_deg, JointMeasurement measured,
                                               std::string* problem) {
  const double deg_per_tick = model.radians_per_tick() / kRadPerDeg;
  const double turned_deg = (measured.check_ticks - measured.zero_ticks) * deg_per_tick;
  if (std::abs(turned_deg) < std::abs(check_pose_deg) / 2) {
    *problem = "turned only " + std::to_string(static_cast<int>(std::lround(turned_deg))) +
               "° between the zero and the check pose, where " +
               std::to_string(static_cast<int>(check_pose_deg)) +
               "° was asked; set both poses again";
    return std::nullopt;
  }
  JointCalibration result;
  result.zero_offset_ticks = measured.zero_ticks;
  result.direction = (turned_deg > 0) == (check_pose_deg > 0) ? 1 : -1;
  result.check_angle_deg = result.direction * turned_deg;
  const auto ticks_at = [&](double deg) {
    return result.zero_offset_ticks + result.direction * deg / deg_per_tick;
  };
  const double a = ticks_at(limits.min_rad / kRadPerDeg);
  const double b = ticks_at(limits.max_rad / kRadPerDeg);
  const double last_tick = model.position_ticks - 1;
  const double low = std::ceil(std::min(a, b) - 1e-6);
  const double high = std::floor(std::max(a, b) + 1e-6);
  result.limits_clamped = low < 0 || high > last_tick;
  result.min_position_ticks = static_cast<std::int32_t>(std::clamp(low, 0.0, last_tick));
  result.max_position_ticks = static_cast<std::int32_t>(std::clamp(high, 0.0, last_tick));
  return result;
}

double CheckPoseMismatchM(const kinematics::ArmModel& arm,
                          const std::array<double, hardware::kJointCount>& measured_deg) {
  return (arm.ForwardPosition(Radians(measured_deg)) - arm.ForwardPosition(Radians(kCheckPoseDeg)))
      .norm();
}

}  // namespace handpick::dxl_tool
