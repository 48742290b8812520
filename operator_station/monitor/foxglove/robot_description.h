// The arm as a URDF for Foxglove's 3D panel: links "<robot>/base", "<robot>/link1" ..
// "<robot>/link4", "<robot>/gripper" (the frames of the "/<robot>/tf" transforms) joined by
// fixed joints at the zero pose, each link drawn as a cylinder from its parent's origin. The
// live pose comes from the tf channel, which names the same parent -> child edges.
#pragma once

#include <string>
#include <string_view>

#include "shared/kinematics/arm_model.h"

namespace handpick::foxglove_bridge {

// The parameter that carries a robot's URDF: "/<robot>/robot_description".
std::string RobotDescriptionParameter(std::string_view robot_id);

std::string RobotDescriptionUrdf(const kinematics::ArmModel& arm, std::string_view robot_id);

}  // namespace handpick::foxglove_bridge
