// One Foxglove client's subscriptions: the client picks a subscription id per channel it wants;
// message data carries that id. Small flat vectors: a client subscribes to tens of channels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace handpick::foxglove_bridge {

class ClientSubscriptions {
 public:
  // "" on success; otherwise why it was refused (the id is already in use).
  std::string Subscribe(std::uint32_t subscription_id, std::uint32_t channel_id);
  // False when the client had no such subscription.
  bool Unsubscribe(std::uint32_t subscription_id);
  // Drops every subscription of `channel_id` (the channel was unadvertised).
  void RemoveChannel(std::uint32_t channel_id);

  // Calls `visit(subscription_id)` for each subscription of `channel_id`; no allocation.
  template <class Visit>
  void ForEachSubscriptionOf(std::uint32_t channel_id, Visit&& visit) const {
    for (const Entry& entry : entries_) {
      if (entry.channel_id == channel_id) visit(entry.subscription_id);
    }
  }
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::uint32_t subscription_id;
    std::uint32_t channel_id;
  };
  std::vector<Entry> entries_;
};

}  // namespace handpick::foxglove_bridge
