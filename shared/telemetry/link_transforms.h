// The arm's link frames for Foxglove's 3D panel: base -> link1 -> link2 -> link3 -> link4 ->
// gripper, each the D-H link of shared/kinematics (link4's origin is the gripper point; the
// gripper frame coincides with it so panels can follow "gripper").
#pragma once

#include <cstdint>
#include <string_view>

#include "foxglove/FrameTransforms.pb.h"
#include "handpick_robot.h"
#include "shared/kinematics/arm_model.h"
#include "shared/kinematics/joint_vector.h"

namespace handpick::telemetry {

// Frames per arm: base->link1 ... link3->link4 and link4->gripper.
inline constexpr int kLinkTransformCount = kinematics::kJointCount + 1;

// Frame names in order: "base", "link1" .. "link4", "gripper" (index 0 .. kJointCount + 1).
std::string_view LinkFrameName(int index);

// The joint angles of a JointState's arm joints (positions as read from the servos), radians.
kinematics::JointVector JointAnglesOf(const handpick_JointState& state);

// Fills `out` with the parent->child transform of every link at `time_ns` (Unix epoch,
// nanoseconds); frame ids are `frame_prefix` + LinkFrameName ("arm1/" + "link2"). Reuses the
// allocations already in `out`.
void FillLinkTransforms(const kinematics::ArmModel& arm, const kinematics::JointVector& joints_rad,
                        std::int64_t time_ns, std::string_view frame_prefix,
                        foxglove::FrameTransforms* out);

// As FillLinkTransforms, into a new message.
foxglove::FrameTransforms LinkTransforms(const kinematics::ArmModel& arm,
                                         const kinematics::JointVector& joints_rad,
                                         std::int64_t time_ns, std::string_view frame_prefix = {});

}  // namespace handpick::telemetry
