// Every enum value of the wire contract has its IDL name (independent lists written from
// idl/*.idl, so a reordered or renamed value fails here).
#include "shared/wire/wire_enum_names.h"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace handpick::wire {
namespace {

template <class Enum, class NameOf>
void ExpectNames(NameOf name_of, const std::vector<std::string_view>& expected) {
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(name_of(static_cast<Enum>(i)), expected[i]) << "value " << i;
  }
  EXPECT_EQ(name_of(static_cast<Enum>(expected.size())), kUnknownEnumName);
  EXPECT_EQ(name_of(static_cast<Enum>(-1)), kUnknownEnumName);
}

TEST(WireEnumNames, GestureKinds) {
  ExpectNames<handpick_GestureKind>(
      GestureKindName,
      {"GESTURE_NONE", "GESTURE_TAP", "GESTURE_DOUBLE_TAP", "GESTURE_PINCH", "GESTURE_HARVEST"});
}

TEST(WireEnumNames, RobotModes) {
  ExpectNames<handpick_RobotMode>(RobotModeName,
                                  {"MODE_IDLE", "MODE_ZERO", "MODE_PICKING_READY", "MODE_DROP",
                                   "MODE_HARVESTING", "MODE_SAFE_STOP", "MODE_EMERGENCY_STOP"});
}

TEST(WireEnumNames, HarvestPhases) {
  ExpectNames<handpick_HarvestPhase>(
      HarvestPhaseName, {"PHASE_IDLE", "PHASE_GRIP", "PHASE_CUT", "PHASE_TWIST", "PHASE_RETREAT",
                         "PHASE_MOVE_TO_BASKET", "PHASE_RELEASE", "PHASE_RETURN"});
}

TEST(WireEnumNames, FaultCodes) {
  ExpectNames<handpick_FaultCode>(
      FaultCodeName,
      {"FAULT_NONE", "FAULT_BAD_TARGET", "FAULT_TARGET_UNREACHABLE", "FAULT_OPERATOR_LINK_LOST",
       "FAULT_SERVO_TIMEOUT", "FAULT_SERVO_CORRUPT", "FAULT_SERVO_OVERLOAD",
       "FAULT_SERVO_OVER_TEMPERATURE", "FAULT_SERVO_VOLTAGE", "FAULT_SERVO_ERROR", "FAULT_TOOL",
       "FAULT_EMERGENCY_STOP", "FAULT_COMMAND_REFUSED", "FAULT_PICK_ABORTED",
       "FAULT_WIRE_VERSION_MISMATCH", "FAULT_SELF_CHECK_FAILED", "FAULT_CONFIGURATION",
       "FAULT_INTERNAL", "FAULT_PICK_INTERRUPTED"});
}

TEST(WireEnumNames, FaultSeverities) {
  ExpectNames<handpick_FaultSeverity>(FaultSeverityName, {"SEVERITY_INFO", "SEVERITY_WARNING",
                                                          "SEVERITY_ERROR", "SEVERITY_CRITICAL"});
}

TEST(WireEnumNames, CommandKinds) {
  ExpectNames<handpick_CommandKind>(
      CommandKindName, {"CMD_ZERO_MODE", "CMD_PICKING_READY_MODE", "CMD_DROP_MODE",
                        "CMD_TRACKING_ON", "CMD_TRACKING_OFF", "CMD_PICK", "CMD_SET_SPEED",
                        "CMD_SET_HARVEST_GESTURE", "CMD_EMERGENCY_STOP", "CMD_FAULT_RESET",
                        "CMD_SELF_CHECK", "CMD_REARM", "CMD_CONFIRM_YES", "CMD_CONFIRM_NO"});
}

TEST(WireEnumNames, LinkStates) {
  ExpectNames<handpick_LinkState>(LinkStateName,
                                  {"LINK_NEVER", "LINK_OK", "LINK_LOST", "LINK_TIMED_OUT"});
}

TEST(WireEnumNames, SelfCheckResults) {
  ExpectNames<handpick_SelfCheckResult>(
      SelfCheckResultName, {"CHECK_NOT_RUN", "CHECK_RUNNING", "CHECK_PASSED", "CHECK_FAILED"});
}

TEST(WireEnumNames, HarvestOutcomes) {
  ExpectNames<handpick_HarvestOutcome>(HarvestOutcomeName,
                                       {"OUTCOME_STARTED", "OUTCOME_COMPLETED", "OUTCOME_ABORTED",
                                        "OUTCOME_TIMEOUT", "OUTCOME_INTERRUPTED"});
}

TEST(WireEnumNames, CameraStates) {
  ExpectNames<handpick_CameraState>(
      CameraStateName, {"CAMERA_STARTING", "CAMERA_STREAMING", "CAMERA_NO_DEVICE", "CAMERA_STALLED",
                        "CAMERA_FAILED", "CAMERA_STOPPED"});
}

TEST(WireEnumNames, CameraSignalKinds) {
  ExpectNames<handpick_CameraSignalKind>(
      CameraSignalKindName,
      {"SIGNAL_JOIN", "SIGNAL_OFFER", "SIGNAL_ANSWER", "SIGNAL_ICE", "SIGNAL_LEAVE"});
}

TEST(WireEnumNames, WithoutPrefixDropsTheFirstWordOnly) {
  EXPECT_EQ(WithoutPrefix("MODE_PICKING_READY"), "PICKING_READY");
  EXPECT_EQ(WithoutPrefix("FAULT_SERVO_OVER_TEMPERATURE"), "SERVO_OVER_TEMPERATURE");
  EXPECT_EQ(WithoutPrefix("UNKNOWN"), "UNKNOWN");
}

TEST(WireEnumNames, DisplayNameIsLowerCaseWithoutPrefix) {
  EXPECT_EQ(DisplayName("MODE_EMERGENCY_STOP"), "emergency_stop");
  EXPECT_EQ(DisplayName("LINK_TIMED_OUT"), "timed_out");
}

}  // namespace
}  // namespace handpick::wire
