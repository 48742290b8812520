// Names of the wire contract's enum values exactly as idl/*.idl spells them ("MODE_IDLE"),
// for JSON, logs and displays. Pure functions; a value this build does not know (a newer
// peer) is named "UNKNOWN".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "handpick_camera_signal.h"
#include "handpick_operator.h"
#include "handpick_robot.h"

namespace handpick::wire {

inline constexpr std::string_view kUnknownEnumName = "UNKNOWN";

std::string_view GestureKindName(const handpick_GestureKind& value);
std::string_view RobotModeName(const handpick_RobotMode& value);
std::string_view HarvestPhaseName(const handpick_HarvestPhase& value);
std::string_view FaultCodeName(const handpick_FaultCode& value);
std::string_view FaultSeverityName(const handpick_FaultSeverity& value);
std::string_view CommandKindName(const handpick_CommandKind& value);
std::string_view LinkStateName(const handpick_LinkState& value);
std::string_view SelfCheckResultName(const handpick_SelfCheckResult& value);
std::string_view HarvestOutcomeName(const handpick_HarvestOutcome& value);
std::string_view CameraStateName(const handpick_CameraState& value);
std::string_view CameraSignalKindName(const handpick_CameraSignalKind& value);

// The servos of JointState's fixed arrays by position, as idl/handpick_robot.idl orders them:
// joints[] "waist", "shoulder", "elbow", "wrist_pitch"; tools[] "wrist_twist", "gripper".
// "" past the end.
std::string_view JointSlotName(std::size_t joint);
std::string_view ToolSlotName(std::size_t tool);

// The name without its IDL prefix, for narrow displays: "MODE_PICKING_READY" -> "PICKING_READY".
std::string_view WithoutPrefix(std::string_view enum_name);
// WithoutPrefix in lower case, for status lines: "MODE_EMERGENCY_STOP" -> "emergency_stop".
std::string DisplayName(std::string_view enum_name);

}  // namespace handpick::wire
