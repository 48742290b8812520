// Readable names of the numeric fields of the samples the robot takes in, by offset; the tests
// check this table against the fields Cyclone's type descriptor lists (wire_numeric_fields.h),
// so a field added to the IDL fails the test until it is named here and tried.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "handpick_operator.h"
#include "tests/hardening/wire_numeric_fields.h"

namespace handpick::hardening {

struct NamedOffset {
  const char* name;
  std::size_t offset;
};

#define HANDPICK_FIELD(type, member) \
  NamedOffset { #member, offsetof(type, member) }
inline constexpr NamedOffset kTargetPoseNumbers[] = {
    HANDPICK_FIELD(handpick_TargetPose, wire_version),
    HANDPICK_FIELD(handpick_TargetPose, session_id),
    HANDPICK_FIELD(handpick_TargetPose, seq),
    HANDPICK_FIELD(handpick_TargetPose, source_time_us),
    HANDPICK_FIELD(handpick_TargetPose, capture_time_us),
    HANDPICK_FIELD(handpick_TargetPose, send_time_us),
    HANDPICK_FIELD(handpick_TargetPose, position_m.x),
    HANDPICK_FIELD(handpick_TargetPose, position_m.y),
    HANDPICK_FIELD(handpick_TargetPose, position_m.z),
    HANDPICK_FIELD(handpick_TargetPose, approach_pitch_rad),
    HANDPICK_FIELD(handpick_TargetPose, wrist_twist_rad),
    HANDPICK_FIELD(handpick_TargetPose, hand_frame_id),
    HANDPICK_FIELD(handpick_TargetPose, capture_mono_us),
    HANDPICK_FIELD(handpick_TargetPose, send_mono_us),
    HANDPICK_FIELD(handpick_TargetPose, echo_robot_mono_us),
    HANDPICK_FIELD(handpick_TargetPose, echo_receive_mono_us),
};
inline constexpr NamedOffset kOperatorCommandNumbers[] = {
    HANDPICK_FIELD(handpick_OperatorCommand, wire_version),
    HANDPICK_FIELD(handpick_OperatorCommand, session_id),
    HANDPICK_FIELD(handpick_OperatorCommand, seq),
    HANDPICK_FIELD(handpick_OperatorCommand, speed_fraction),
    HANDPICK_FIELD(handpick_OperatorCommand, time_us),
};
inline constexpr NamedOffset kGestureEventNumbers[] = {
    HANDPICK_FIELD(handpick_GestureEvent, wire_version),
    HANDPICK_FIELD(handpick_GestureEvent, session_id),
    HANDPICK_FIELD(handpick_GestureEvent, seq),
    HANDPICK_FIELD(handpick_GestureEvent, time_us),
    HANDPICK_FIELD(handpick_GestureEvent, position_m.x),
    HANDPICK_FIELD(handpick_GestureEvent, position_m.y),
    HANDPICK_FIELD(handpick_GestureEvent, position_m.z),
};
#undef HANDPICK_FIELD

// The name of the field at `field.offset`, or "" when the table has none.
inline std::string NameOf(std::span<const NamedOffset> table, const NumericField& field) {
  for (const NamedOffset& entry : table) {
    if (entry.offset == field.offset) return entry.name;
  }
  return "";
}

}  // namespace handpick::hardening
