// The topics of the wire contract by short name ("joint_state") and DDS name
// ("handpick_joint_state"), for command lines and recorders. Pure functions.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace handpick::monitor {

enum class TopicId {
  kTargetPose,
  kGestureEvent,
  kOperatorCommand,
  kHandFrame,
  kJointState,
  kRobotStatus,
  kHarvestEvent,
  kFault,
};

inline constexpr std::array<TopicId, 8> kAllTopics = {
    TopicId::kTargetPose, TopicId::kGestureEvent, TopicId::kOperatorCommand, TopicId::kHandFrame,
    TopicId::kJointState, TopicId::kRobotStatus,  TopicId::kHarvestEvent,    TopicId::kFault};

// "target_pose", "joint_state", ...
std::string_view ShortTopicName(TopicId topic);
// The DDS topic name from shared/dds/topic_traits.h: "handpick_target_pose", ...
std::string_view DdsTopicName(TopicId topic);
// Accepts the short or the DDS name; empty when `name` is neither.
std::optional<TopicId> ParseTopicName(std::string_view name);
// "target_pose, gesture_event, ..., fault" for usage messages.
std::string TopicNameList();

}  // namespace handpick::monitor
