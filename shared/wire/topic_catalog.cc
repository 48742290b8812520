#include "shared/wire/topic_catalog.h"

#include <cstddef>

namespace handpick::wire {

std::string_view ShortTopicName(TopicId topic) {
  // The DDS names are "handpick_" + the short name (checked by the unit test).
  return DdsTopicName(topic).substr(std::string_view("handpick_").size());
}

std::string_view DdsTopicName(TopicId topic) {
#define HANDPICK_WIRE_DDS_NAME(id, c_type, dds_name, role, mirror) dds_name,
  static constexpr std::array<std::string_view, kAllTopics.size()> kDdsNames = {
      HANDPICK_WIRE_TOPICS(HANDPICK_WIRE_DDS_NAME)};
#undef HANDPICK_WIRE_DDS_NAME
  const auto index = static_cast<std::size_t>(topic);
  return index < kDdsNames.size() ? kDdsNames[index] : "handpick_unknown";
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

}  // namespace handpick::wire
