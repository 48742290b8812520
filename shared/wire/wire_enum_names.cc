#include "shared/wire/wire_enum_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace handpick::wire {
namespace {

// Each table lists the names in the IDL's declaration order, so index == enum value.
// The field is read as the 32-bit integer it is on the wire: a value outside the enum (a newer or
// broken sender) must be named "unknown", and loading it as the enum type would be undefined.
template <std::size_t N, typename Enum>
std::string_view NameAt(const std::array<std::string_view, N>& names, const Enum& field) {
  static_assert(sizeof(Enum) == sizeof(std::int32_t));
  std::int32_t value = 0;
  std::memcpy(&value, &field, sizeof value);
  if (value < 0 || static_cast<std::size_t>(value) >= N) return kUnknownEnumName;
  return names[static_cast<std::size_t>(value)];
}

constexpr std::array<std::string_view, 5> kGestureKinds = {
    "GESTURE_NONE", "GESTURE_TAP", "GESTURE_DOUBLE_TAP", "GESTURE_PINCH", "GESTURE_HARVEST"};

constexpr std::array<std::string_view, 7> kRobotModes = {
    "MODE_IDLE",       "MODE_ZERO",      "MODE_PICKING_READY", "MODE_DROP",
    "MODE_HARVESTING", "MODE_SAFE_STOP", "MODE_EMERGENCY_STOP"};

constexpr std::array<std::string_view, 8> kHarvestPhases = {
    "PHASE_IDLE",    "PHASE_GRIP",           "PHASE_CUT",     "PHASE_TWIST",
    "PHASE_RETREAT", "PHASE_MOVE_TO_BASKET", "PHASE_RELEASE", "PHASE_RETURN"};

constexpr std::array<std::string_view, 19> kFaultCodes = {"FAULT_NONE",
                                                          "FAULT_BAD_TARGET",
                                                          "FAULT_TARGET_UNREACHABLE",
                                                          "FAULT_OPERATOR_LINK_LOST",
                                                          "FAULT_SERVO_TIMEOUT",
                                                          "FAULT_SERVO_CORRUPT",
                                                          "FAULT_SERVO_OVERLOAD",
                                                          "FAULT_SERVO_OVER_TEMPERATURE",
                                                          "FAULT_SERVO_VOLTAGE",
                                                          "FAULT_SERVO_ERROR",
                                                          "FAULT_TOOL",
                                                          "FAULT_EMERGENCY_STOP",
                                                          "FAULT_COMMAND_REFUSED",
                                                          "FAULT_PICK_ABORTED",
                                                          "FAULT_WIRE_VERSION_MISMATCH",
                                                          "FAULT_SELF_CHECK_FAILED",
                                                          "FAULT_CONFIGURATION",
                                                          "FAULT_INTERNAL",
                                                          "FAULT_PICK_INTERRUPTED"};

constexpr std::array<std::string_view, 4> kFaultSeverities = {
    "SEVERITY_INFO", "SEVERITY_WARNING", "SEVERITY_ERROR", "SEVERITY_CRITICAL"};

constexpr std::array<std::string_view, 14> kCommandKinds = {
    "CMD_ZERO_MODE",   "CMD_PICKING_READY_MODE",  "CMD_DROP_MODE",
    "CMD_TRACKING_ON", "CMD_TRACKING_OFF",        "CMD_PICK",
    "CMD_SET_SPEED",   "CMD_SET_HARVEST_GESTURE", "CMD_EMERGENCY_STOP",
    "CMD_FAULT_RESET", "CMD_SELF_CHECK",          "CMD_REARM",
    "CMD_CONFIRM_YES", "CMD_CONFIRM_NO"};

constexpr std::array<std::string_view, 4> kLinkStates = {"LINK_NEVER", "LINK_OK", "LINK_LOST",
                                                         "LINK_TIMED_OUT"};

constexpr std::array<std::string_view, 4> kSelfCheckResults = {"CHECK_NOT_RUN", "CHECK_RUNNING",
                                                               "CHECK_PASSED", "CHECK_FAILED"};

constexpr std::array<std::string_view, 5> kHarvestOutcomes = {
    "OUTCOME_STARTED", "OUTCOME_COMPLETED", "OUTCOME_ABORTED", "OUTCOME_TIMEOUT",
    "OUTCOME_INTERRUPTED"};

constexpr std::array<std::string_view, 6> kCameraStates = {"CAMERA_STARTING",  "CAMERA_STREAMING",
                                                           "CAMERA_NO_DEVICE", "CAMERA_STALLED",
                                                           "CAMERA_FAILED",    "CAMERA_STOPPED"};
constexpr std::array<std::string_view, 5> kCameraSignalKinds = {
    "SIGNAL_JOIN", "SIGNAL_OFFER", "SIGNAL_ANSWER", "SIGNAL_ICE", "SIGNAL_LEAVE"};

// A table shorter or longer than its enum fails the build instead of naming values wrongly.
static_assert(kGestureKinds.size() == handpick_GESTURE_HARVEST + 1);
static_assert(kRobotModes.size() == handpick_MODE_EMERGENCY_STOP + 1);
static_assert(kHarvestPhases.size() == handpick_PHASE_RETURN + 1);
static_assert(kFaultCodes.size() == handpick_FAULT_PICK_INTERRUPTED + 1);
static_assert(kFaultSeverities.size() == handpick_SEVERITY_CRITICAL + 1);
static_assert(kCommandKinds.size() == handpick_CMD_CONFIRM_NO + 1);
static_assert(kLinkStates.size() == handpick_LINK_TIMED_OUT + 1);
static_assert(kSelfCheckResults.size() == handpick_CHECK_FAILED + 1);
static_assert(kHarvestOutcomes.size() == handpick_OUTCOME_INTERRUPTED + 1);
static_assert(kCameraStates.size() == handpick_CAMERA_STOPPED + 1);
static_assert(kCameraSignalKinds.size() == handpick_SIGNAL_LEAVE + 1);

}  // namespace

std::string_view GestureKindName(const handpick_GestureKind& value) {
  return NameAt(kGestureKinds, value);
}
std::string_view RobotModeName(const handpick_RobotMode& value) {
  return NameAt(kRobotModes, value);
}
std::string_view HarvestPhaseName(const handpick_HarvestPhase& value) {
  return NameAt(kHarvestPhases, value);
}
std::string_view FaultCodeName(const handpick_FaultCode& value) {
  return NameAt(kFaultCodes, value);
}
std::string_view FaultSeverityName(const handpick_FaultSeverity& value) {
  return NameAt(kFaultSeverities, value);
}
std::string_view CommandKindName(const handpick_CommandKind& value) {
  return NameAt(kCommandKinds, value);
}
std::string_view LinkStateName(const handpick_LinkState& value) {
  return NameAt(kLinkStates, value);
}
std::string_view SelfCheckResultName(const handpick_SelfCheckResult& value) {
  return NameAt(kSelfCheckResults, value);
}
std::string_view HarvestOutcomeName(const handpick_HarvestOutcome& value) {
  return NameAt(kHarvestOutcomes, value);
}
std::string_view CameraSignalKindName(const handpick_CameraSignalKind& value) {
  return NameAt(kCameraSignalKinds, value);
}

std::string_view JointSlotName(std::size_t joint) {
  constexpr std::array<std::string_view, handpick_JOINT_COUNT> kNames = {"waist", "shoulder",
                                                                         "elbow", "wrist_pitch"};
  return joint < kNames.size() ? kNames[joint] : std::string_view();
}

std::string_view ToolSlotName(std::size_t tool) {
  constexpr std::array<std::string_view, handpick_TOOL_COUNT> kNames = {"wrist_twist", "gripper"};
  return tool < kNames.size() ? kNames[tool] : std::string_view();
}

std::string_view WithoutPrefix(std::string_view enum_name) {
  const std::size_t underscore = enum_name.find('_');
  if (underscore == std::string_view::npos) return enum_name;
  return enum_name.substr(underscore + 1);
}

std::string DisplayName(std::string_view enum_name) {
  std::string name(WithoutPrefix(enum_name));
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

std::string_view CameraStateName(const handpick_CameraState& value) {
  return NameAt(kCameraStates, value);
}

}  // namespace handpick::wire
