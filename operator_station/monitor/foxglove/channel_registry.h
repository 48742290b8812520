// The channels the live view has advertised: one per (robot, handpick channel), numbered from 1
// in order of first appearance, with the robot each belongs to and when it last carried data.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "operator_station/monitor/foxglove/foxglove_protocol.h"

namespace handpick::foxglove_bridge {

class ChannelRegistry {
 public:
  // The channel id of `topic`, if advertised.
  std::optional<std::uint32_t> Find(std::string_view topic) const;
  // Adds a channel (the topic must not exist yet) and returns its advert.
  const ChannelAdvert& Add(std::string topic, std::string robot_id, std::string schema_name,
                           std::string schema_base64);
  bool Contains(std::uint32_t channel_id) const { return channels_.count(channel_id) > 0; }
  // Removes and returns the ids of every channel of `robot_id`.
  std::vector<std::uint32_t> RemoveRobot(std::string_view robot_id);
  // Every advertised channel, by id.
  std::vector<ChannelAdvert> All() const;
  std::size_t size() const { return channels_.size(); }

 private:
  struct Channel {
    ChannelAdvert advert;
    std::string robot_id;
  };
  std::map<std::uint32_t, Channel> channels_;
  std::map<std::string, std::uint32_t, std::less<>> ids_by_topic_;
  std::uint32_t next_id_ = 1;
};

}  // namespace handpick::foxglove_bridge
