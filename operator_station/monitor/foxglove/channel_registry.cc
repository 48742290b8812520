#include "operator_station/monitor/foxglove/channel_registry.h"

namespace handpick::foxglove_bridge {

std::optional<std::uint32_t> ChannelRegistry::Find(std::string_view topic) const {
  const auto found = ids_by_topic_.find(topic);
  if (found == ids_by_topic_.end()) return std::nullopt;
  return found->second;
}

const ChannelAdvert& ChannelRegistry::Add(std::string topic, std::string robot_id,
                                          std::string schema_name, std::string schema_base64) {
  const std::uint32_t id = next_id_++;
  ids_by_topic_[topic] = id;
  Channel& channel = channels_[id];
  channel.advert = {.id = id,
                    .topic = std::move(topic),
                    .schema_name = std::move(schema_name),
                    .schema_base64 = std::move(schema_base64)};
  channel.robot_id = std::move(robot_id);
  return channel.advert;
}

std::vector<std::uint32_t> ChannelRegistry::RemoveRobot(std::string_view robot_id) {
  std::vector<std::uint32_t> removed;
  for (auto it = channels_.begin(); it != channels_.end();) {
    if (it->second.robot_id != robot_id) {
      ++it;
      continue;
    }
    removed.push_back(it->first);
    ids_by_topic_.erase(it->second.advert.topic);
    it = channels_.erase(it);
  }
  return removed;
}

std::vector<ChannelAdvert> ChannelRegistry::All() const {
  std::vector<ChannelAdvert> all;
  all.reserve(channels_.size());
  for (const auto& [id, channel] : channels_) all.push_back(channel.advert);
  return all;
}

}  // namespace handpick::foxglove_bridge
