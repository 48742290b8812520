// Conversions between the DDS wire types (idl/*.idl, C structs) and their protobuf mirrors
// (proto/handpick/telemetry/*.proto). The *Into forms reuse the target's allocations, so a
// tap converting every sample into one message object allocates only while it warms up.
#pragma once

#include "foxglove/Log.pb.h"
#include "handpick/telemetry/operator.pb.h"
#include "handpick/telemetry/robot.pb.h"
#include "handpick_operator.h"
#include "handpick_robot.h"

namespace handpick::telemetry {

// DDS -> protobuf, into an existing message (cleared first).
void ToProtoInto(const handpick_TargetPose& in, TargetPose* out);
void ToProtoInto(const handpick_GestureEvent& in, GestureEvent* out);
void ToProtoInto(const handpick_OperatorCommand& in, OperatorCommand* out);
void ToProtoInto(const handpick_HandFrameSample& in, HandFrameSample* out);
void ToProtoInto(const handpick_JointState& in, JointState* out);
void ToProtoInto(const handpick_RobotStatus& in, RobotStatus* out);
void ToProtoInto(const handpick_HarvestEvent& in, HarvestEvent* out);
void ToProtoInto(const handpick_Fault& in, Fault* out);

// DDS -> protobuf as a new message.
TargetPose ToProto(const handpick_TargetPose& in);
GestureEvent ToProto(const handpick_GestureEvent& in);
OperatorCommand ToProto(const handpick_OperatorCommand& in);
HandFrameSample ToProto(const handpick_HandFrameSample& in);
JointState ToProto(const handpick_JointState& in);
RobotStatus ToProto(const handpick_RobotStatus& in);
HarvestEvent ToProto(const handpick_HarvestEvent& in);
Fault ToProto(const handpick_Fault& in);

// protobuf -> DDS (replay). Strings longer than the wire bound are truncated; missing array
// entries are zero. `out` is overwritten entirely.
void FromProto(const TargetPose& in, handpick_TargetPose* out);
void FromProto(const GestureEvent& in, handpick_GestureEvent* out);
void FromProto(const OperatorCommand& in, handpick_OperatorCommand* out);
void FromProto(const HandFrameSample& in, handpick_HandFrameSample* out);
void FromProto(const JointState& in, handpick_JointState* out);
void FromProto(const RobotStatus& in, handpick_RobotStatus* out);
void FromProto(const HarvestEvent& in, handpick_HarvestEvent* out);
void FromProto(const Fault& in, handpick_Fault* out);

// A fault as a Foxglove log line: level from the severity (CRITICAL -> FATAL), message
// "FAULT_SERVO_TIMEOUT raised (joint 2): <text>" or "... cleared", name "robot_server/<robot>".
void FaultLogInto(const handpick_Fault& fault, foxglove::Log* out);

}  // namespace handpick::telemetry
