// The topics of the wire contract by short name ("joint_state") and DDS name
// ("handpick_joint_state"), for command lines and recorders, from the topic table
// (wire_topics.h). Pure functions.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "shared/wire/wire_topics.h"

namespace handpick::wire {

#define HANDPICK_WIRE_TOPIC_ID(id, c_type, dds_name, role, mirror) id,
enum class TopicId { HANDPICK_WIRE_TOPICS(HANDPICK_WIRE_TOPIC_ID) };

inline constexpr std::array kAllTopics = {
#define HANDPICK_WIRE_QUALIFIED_TOPIC_ID(id, c_type, dds_name, role, mirror) TopicId::id,
    HANDPICK_WIRE_TOPICS(HANDPICK_WIRE_QUALIFIED_TOPIC_ID)};
#undef HANDPICK_WIRE_QUALIFIED_TOPIC_ID
#undef HANDPICK_WIRE_TOPIC_ID

// "target_pose", "joint_state", ...
std::string_view ShortTopicName(TopicId topic);
// The DDS topic name (also dds::TopicTraits<T>::kName): "handpick_target_pose", ...
std::string_view DdsTopicName(TopicId topic);
// Accepts the short or the DDS name; empty when `name` is neither.
std::optional<TopicId> ParseTopicName(std::string_view name);
// "target_pose, gesture_event, ..., fault" for usage messages.
std::string TopicNameList();

}  // namespace handpick::wire
