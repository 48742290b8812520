// Joint-space types of the positioning arm and the angle helpers every kinematics file uses.
#pragma once

#include <Eigen/Core>
#include <numbers>

namespace handpick::kinematics {

// Number of joints that position the gripper: waist, shoulder, elbow, wrist pitch.
inline constexpr int kJointCount = 4;

// Index of each positioning joint in a JointVector.
enum JointIndex : int { kWaist = 0, kShoulder = 1, kElbow = 2, kWristPitch = 3 };

// Joint angles in radians, ordered by JointIndex.
using JointVector = Eigen::Matrix<double, kJointCount, 1>;

// Joint limits are inclusive with this slack, so a solution exactly on a limit (a straight
// elbow at 0°) survives the rounding of atan2, radians.
inline constexpr double kLimitSlackRad = 1e-12;

// True when `angle_rad` is inside [min_rad, max_rad] give or take kLimitSlackRad.
inline constexpr bool WithinLimits(double angle_rad, double min_rad, double max_rad) {
  return angle_rad >= min_rad - kLimitSlackRad && angle_rad <= max_rad + kLimitSlackRad;
}

// Human-readable joint name ("waist", "shoulder", "elbow", "wrist_pitch"), as in the config.
const char* JointName(int joint);

inline constexpr double DegToRad(double deg) { return deg * (std::numbers::pi / 180.0); }
inline constexpr double RadToDeg(double rad) { return rad * (180.0 / std::numbers::pi); }

// The representative angle + 2πk of `angle_rad` inside [min_rad, max_rad] that is nearest to
// `reference_rad`; when no representative fits, the one nearest to the reference (which the
// caller's limit check then refuses). Used for the waist's wrap and for every other joint alike.
double WrapNearest(double angle_rad, double reference_rad, double min_rad, double max_rad);

}  // namespace handpick::kinematics
