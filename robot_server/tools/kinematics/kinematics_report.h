// What handpick-kinematics prints: forward and inverse results as text for people and as
// JSON for scripts, in degrees and metres.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "shared/kinematics/arm_model.h"
#include "shared/kinematics/ik_result.h"

namespace handpick::tools {

// {"position_m":[x,y,z],"pitch_deg":p,"joints_deg":[…]}
nlohmann::json ForwardJson(const kinematics::JointVector& joints_rad,
                           const kinematics::ArmPose& pose);
std::string ForwardText(const kinematics::JointVector& joints_rad, const kinematics::ArmPose& pose);

// {"reachable":true,"joints_deg":[…],"error_m":e} or {"reachable":false,"reason":"…",
// "message":"…"}, plus "candidates":[…] when `with_candidates`.
nlohmann::json InverseJson(const kinematics::IkResult& result, bool with_candidates);
std::string InverseText(const kinematics::IkResult& result, bool with_candidates);

// Parses "θ1,θ2,θ3,θ4" in degrees into radians. Throws std::invalid_argument naming `flag`.
kinematics::JointVector ParseJointListDeg(const std::string& text, const std::string& flag);

}  // namespace handpick::tools
