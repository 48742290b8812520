#include "operator_station/monitor/foxglove/client_subscriptions.h"

#include <algorithm>

namespace handpick::foxglove_bridge {

std::string ClientSubscriptions::Subscribe(std::uint32_t subscription_id,
                                           std::uint32_t channel_id) {
  const bool taken = std::any_of(entries_.begin(), entries_.end(), [&](const Entry& entry) {
    return entry.subscription_id == subscription_id;
  });
  if (taken) {
    return "subscription id " + std::to_string(subscription_id) +
           " is already in use; unsubscribe it first or pick another id";
  }
  entries_.push_back({subscription_id, channel_id});
  return {};
}

bool ClientSubscriptions::Unsubscribe(std::uint32_t subscription_id) {
  return std::erase_if(entries_, [&](const Entry& entry) {
           return entry.subscription_id == subscription_id;
         }) > 0;
}

void ClientSubscriptions::RemoveChannel(std::uint32_t channel_id) {
  std::erase_if(entries_, [&](const Entry& entry) { return entry.channel_id == channel_id; });
}

}  // namespace handpick::foxglove_bridge
