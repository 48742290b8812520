// Maps each generated C type of the wire contract to its topic name, descriptor and role.
// Topic names use only [A-Za-z0-9_] so every DDS implementation and tool accepts them.
#pragma once

#include <concepts>
#include <cstdint>

#include "handpick.h"
#include "shared/dds/qos.h"

namespace handpick::dds {

// Specialised below for every topic type; a type without a specialisation is not a topic.
template <class T>
struct TopicTraits;

#define HANDPICK_DDS_TOPIC(type, topic_name, topic_role)                       \
  template <>                                                                  \
  struct TopicTraits<type> {                                                   \
    static constexpr const char* kName = topic_name;                           \
    static constexpr Role kRole = topic_role;                                  \
    static const dds_topic_descriptor_t* Descriptor() { return &type##_desc; } \
  }

HANDPICK_DDS_TOPIC(handpick_TargetPose, "handpick_target_pose", Role::kTarget);
HANDPICK_DDS_TOPIC(handpick_GestureEvent, "handpick_gesture_event", Role::kCommand);
HANDPICK_DDS_TOPIC(handpick_OperatorCommand, "handpick_operator_command", Role::kCommand);
HANDPICK_DDS_TOPIC(handpick_HandFrameSample, "handpick_hand_frame", Role::kTelemetry);
HANDPICK_DDS_TOPIC(handpick_JointState, "handpick_joint_state", Role::kTelemetry);
HANDPICK_DDS_TOPIC(handpick_RobotStatus, "handpick_robot_status", Role::kStatus);
HANDPICK_DDS_TOPIC(handpick_HarvestEvent, "handpick_harvest_event", Role::kEvent);
HANDPICK_DDS_TOPIC(handpick_Fault, "handpick_fault", Role::kEvent);

#undef HANDPICK_DDS_TOPIC

// A wire-contract topic type: keyed by a fixed-size robot_id and carrying wire_version.
template <class T>
concept WireType = requires(const T& sample) {
  { TopicTraits<T>::kName } -> std::convertible_to<const char*>;
  { TopicTraits<T>::Descriptor() } -> std::same_as<const dds_topic_descriptor_t*>;
  { sample.robot_id[0] } -> std::convertible_to<char>;
  { sample.wire_version } -> std::convertible_to<std::uint32_t>;
};

}  // namespace handpick::dds
