// The one table of the wire contract's topics. Every per-topic list is expanded from it: the
// DDS topic traits (shared/dds/topic_traits.h), wire::TopicId and its names (topic_catalog.h),
// the run-time type dispatch (topic_dispatch.h), the protobuf mirror of each type and the
// telemetry channels (shared/telemetry). A new topic is one row here plus its IDL, its
// protobuf message, its conversions and its JSON.
//
// Include-free on purpose: shared/dds expands it, so it must not pull in anything above dds.
#pragma once

// X(id, c_type, dds_name, role, mirror), one row per topic in TopicId order:
//   id        wire::TopicId enumerator
//   c_type    the C struct idlc generates from idl/*.idl
//   dds_name  the DDS topic name: "handpick_" + the short name, only [a-z0-9_]
//   role      the dds::Role enumerator choosing its QoS
//   mirror    its protobuf message in handpick::telemetry (shared/wire/proto)
#define HANDPICK_WIRE_TOPICS(X)                                                               \
  X(kTargetPose, handpick_TargetPose, "handpick_target_pose", kTarget, TargetPose)            \
  X(kGestureEvent, handpick_GestureEvent, "handpick_gesture_event", kCommand, GestureEvent)   \
  X(kOperatorCommand, handpick_OperatorCommand, "handpick_operator_command", kCommand,        \
    OperatorCommand)                                                                          \
  X(kHandFrame, handpick_HandFrameSample, "handpick_hand_frame", kTelemetry, HandFrameSample) \
  X(kJointState, handpick_JointState, "handpick_joint_state", kTelemetry, JointState)         \
  X(kRobotStatus, handpick_RobotStatus, "handpick_robot_status", kStatus, RobotStatus)        \
  X(kHarvestEvent, handpick_HarvestEvent, "handpick_harvest_event", kEvent, HarvestEvent)     \
  X(kFault, handpick_Fault, "handpick_fault", kEvent, Fault)                                  \
  X(kCameraStatus, handpick_CameraStatus, "handpick_camera_status", kStatus, CameraStatus)    \
  X(kCameraFrame, handpick_CameraFrame, "handpick_camera_frame", kTelemetry, CameraFrame)     \
  X(kCameraSignal, handpick_CameraSignal, "handpick_camera_signal", kCommand, CameraSignal)
