// The arithmetic of handpick-dxl calibrate, apart from the bus: a joint's zero offset,
// direction and tick limits from its raw positions in the zero pose and in the check pose,
// and the forward-kinematics check of the result. Pure functions.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "robot_server/hardware/dynamixel/control_table.h"
#include "robot_server/hardware/joint_bus_interface.h"
#include "shared/kinematics/arm_model.h"

namespace handpick::dxl_tool {

namespace dxl = hardware::dynamixel;

// The check pose the person sets after the zero pose, degrees per joint (waist, shoulder,
// elbow, wrist pitch) in the arm model's D-H angles: waist a quarter turn counter-clockwise
// seen from above, upper arm straight up, forearm horizontal pointing away from the waist
// axis, hand pointing straight down. Every joint turns 90° from zero, inside the seed's limits.
inline constexpr std::array<double, hardware::kJointCount> kCheckPoseDeg = {90, 90, -90, -90};

// How the person sets the two poses, for the prompts and --help.
std::string ZeroPoseDescription();
std::string CheckPoseDescription();

// One joint's raw positions in the two poses.
struct JointMeasurement {
  std::int32_t zero_ticks = 0;
  std::int32_t check_ticks = 0;
};

struct JointCalibration {
  std::int32_t zero_offset_ticks = 0;
  int direction = 1;
  std::int32_t min_position_ticks = 0;  // the arm model's joint limits in ticks, clamped to
  std::int32_t max_position_ticks = 0;  // the servo's travel
  bool limits_clamped = false;          // the joint's range does not fit the servo's travel
  double check_angle_deg = 0;           // the check pose as measured with this calibration
};

// The calibration of one joint, or nullopt with `problem` saying why (it moved less than half
// the check pose's turn between the poses). Limits are `limits`' min_rad/max_rad.
std::optional<JointCalibration> CalibrateJoint(const dxl::ServoModel& model,
                                               const kinematics::JointModel& limits,
                                               double check_pose_deg, JointMeasurement measured,
                                               std::string* problem);

// Distance between the gripper points of the measured and of the marked check pose, metres.
double CheckPoseMismatchM(const kinematics::ArmModel& arm,
                          const std::array<double, hardware::kJointCount>& measured_deg);

}  // namespace handpick::dxl_tool
