#include "operator_station/monitor/topic_catalog.h"

#include "shared/dds/topic_traits.h"

namespace handpick::monitor {

std::string_view ShortTopicName(TopicId topic) {
  // The DDS names are "handpick_" + the short name (checked by the unit test).
  return DdsTopicName(topic).substr(std::string_view("handpick_").size());
}

std::string_view DdsTopicName(TopicId topic) {
  switch (topic) {
    case TopicId::kTargetPose:
      return dds::TopicTraits<handpick_TargetPose>::kName;
    case TopicId::kGestureEvent:
      return dds::TopicTraits<handpick_GestureEvent>::kName;
    case TopicId::kOperatorCommand:
      return dds::TopicTraits<handpick_OperatorCommand>::kName;
    case TopicId::kHandFrame:
      return dds::TopicTraits<handpick_HandFrameSample>::kName;
    case TopicId::kJointState:
      return dds::TopicTraits<handpick_JointState>::kName;
    case TopicId::kRobotStatus:
      return dds::TopicTraits<handpick_RobotStatus>::kName;
    case TopicId::kHarvestEvent:
      return dds::TopicTraits<handpick_HarvestEvent>::kName;
    case TopicId::kFault:
      return dds::TopicTraits<handpick_Fault>::kName;
  }
  return "handpick_unknown";
}

std::optional<TopicId> ParseTopicName(std::string_view name) {
  for (TopicId topic : kAllTopics) {
    if (name == ShortTopicName(topic) || name == DdsTopicName(topic)) return topic;
  }
  return std::nullopt;
}

std::string TopicNameList() {
  std::string list;
  for (TopicId topic : kAllTopics) {
    if (!list.empty()) list += ", ";
    list += ShortTopicName(topic);
  }
  return list;
}

}  // namespace handpick::monitor
