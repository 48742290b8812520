// Wire-contract samples as JSON objects: every field under its IDL name, enums as their IDL
// names (wire_enum_names.h), bounded strings as text, fixed arrays as JSON arrays. Pure
// functions (they allocate: for monitors, recorders and dashboards, not control loops).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "handpick_camera_signal.h"
#include "handpick_operator.h"
#include "handpick_robot.h"

namespace handpick::wire {

nlohmann::json ToJson(const handpick_Vec3& v);
nlohmann::json ToJson(const handpick_ServoState& servo);
nlohmann::json ToJson(const handpick_SelfCheckItem& item);

nlohmann::json ToJson(const handpick_TargetPose& sample);
nlohmann::json ToJson(const handpick_GestureEvent& sample);
nlohmann::json ToJson(const handpick_OperatorCommand& sample);
nlohmann::json ToJson(const handpick_HandFrameSample& sample);
nlohmann::json ToJson(const handpick_JointState& sample);
// `self_check` holds the first `self_check_count` items only (the rest are unused slots).
nlohmann::json ToJson(const handpick_RobotStatus& sample);
nlohmann::json ToJson(const handpick_HarvestEvent& sample);
nlohmann::json ToJson(const handpick_Fault& sample);
nlohmann::json ToJson(const handpick_CameraStatus& sample);
// The frame's fields and "bytes" (its data's size); the encoded data itself is left out.
nlohmann::json ToJson(const handpick_CameraFrame& sample);
nlohmann::json ToJson(const handpick_CameraSignal& sample);

// One compact line of JSON (no newline). Text a peer sent that is not valid UTF-8 is replaced
// (U+FFFD) instead of throwing.
std::string ToJsonLine(const nlohmann::json& value);

}  // namespace handpick::wire
