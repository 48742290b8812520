#include "operator_station/monitor/foxglove/foxglove_bridge.h"

#include <algorithm>
#include <chrono>

#include "operator_station/monitor/foxglove/base64.h"
#include "operator_station/monitor/foxglove/robot_description.h"
#include "shared/logging/logging.h"
#include "shared/telemetry/descriptor_set.h"

namespace handpick::foxglove_bridge {
namespace {

using Kind = ClientRequest::Kind;

// Distinguishes runs of the server so clients know to drop cached state after a restart.
std::string NewSessionId() {
  return std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
}

}  // namespace

FoxgloveBridge::FoxgloveBridge(BridgeOptions options)
    : options_(std::move(options)), session_id_(NewSessionId()) {}

web::WebSocketHandlers FoxgloveBridge::Handlers() {
  web::WebSocketHandlers handlers;
  handlers.subprotocol = std::string(kSubprotocol);
  handlers.on_open = [this](const web::ClientPtr& client) { OnOpen(client); };
  handlers.on_text = [this](const web::ClientPtr& client, std::string_view text) {
    OnText(client, text);
  };
  handlers.on_close = [this](const web::ClientPtr& client) { OnClose(client); };
  return handlers;
}

void FoxgloveBridge::OnOpen(const web::ClientPtr& connection) {
  static const std::vector<std::string> kCapabilities = {"parameters"};
  const std::lock_guard lock(mutex_);
  connection->SendText(ServerInfoJson(options_.server_name, kCapabilities, session_id_));
  const std::vector<ChannelAdvert> all = channels_.All();
  if (!all.empty()) connection->SendText(AdvertiseJson(all));
  clients_[connection->id()] = Client{.connection = connection, .subscriptions = {}};
  logging::Get("foxglove")
      ->info("client {} connected from {}", connection->id(), connection->remote_address());
}

void FoxgloveBridge::OnClose(const web::ClientPtr& connection) {
  const std::lock_guard lock(mutex_);
  clients_.erase(connection->id());
  logging::Get("foxglove")
      ->info("client {} ({}) disconnected", connection->id(), connection->remote_address());
}

void FoxgloveBridge::OnText(const web::ClientPtr& connection, std::string_view text) {
  const ClientRequest request = ParseClientRequest(text);
  const std::lock_guard lock(mutex_);
  const auto found = clients_.find(connection->id());
  if (found == clients_.end()) return;
  Client& client = found->second;
  switch (request.kind) {
    case Kind::kSubscribe:
      Subscribe(client, request);
      break;
    case Kind::kUnsubscribe:
      Unsubscribe(client, request);
      break;
    case Kind::kGetParameters:
      SendParameters(client, request);
      break;
    case Kind::kUnsupported:
      connection->SendText(StatusJson(StatusLevel::kWarning,
                                      "handpick does not support \"" + request.op +
                                          "\" (it serves read-only telemetry and parameters)"));
      break;
    case Kind::kInvalid:
      connection->SendText(StatusJson(StatusLevel::kError, "bad request: " + request.error));
      break;
  }
}

void FoxgloveBridge::Subscribe(Client& client, const ClientRequest& request) {
  for (const ClientRequest::Subscription& wanted : request.subscriptions) {
    std::string refused = channels_.Contains(wanted.channel_id)
                              ? client.subscriptions.Subscribe(wanted.id, wanted.channel_id)
                              : "channel " + std::to_string(wanted.channel_id) +
                                    " is not advertised (it may have been unadvertised)";
    if (!refused.empty()) {
      client.connection->SendText(
          StatusJson(StatusLevel::kWarning, "cannot subscribe: " + refused));
    }
  }
}

void FoxgloveBridge::Unsubscribe(Client& client, const ClientRequest& request) {
  for (const std::uint32_t id : request.subscription_ids) client.subscriptions.Unsubscribe(id);
}

void FoxgloveBridge::SendParameters(Client& client, const ClientRequest& request) {
  std::vector<Parameter> answer;
  for (const Parameter& parameter : parameters_) {
    const auto& names = request.parameter_names;
    if (names.empty() || std::find(names.begin(), names.end(), parameter.first) != names.end()) {
      answer.push_back(parameter);
    }
  }
  client.connection->SendText(ParameterValuesJson(answer, request.request_id));
}

void FoxgloveBridge::Publish(std::string_view topic, std::string_view robot_id,
                             const google::protobuf::Descriptor* schema,
                             std::int64_t receive_time_ns, std::string_view data) {
  const std::lock_guard lock(mutex_);
  ++messages_in_;
  NoteRobot(robot_id, receive_time_ns);
  const std::optional<std::uint32_t> known = channels_.Find(topic);
  const std::uint32_t channel_id = known ? *known : AdvertiseTopic(topic, robot_id, schema);
  Fanout(channel_id, receive_time_ns, data);
}

void FoxgloveBridge::Fanout(std::uint32_t channel_id, std::int64_t receive_time_ns,
                            std::string_view data) {
  for (auto& entry : clients_) {
    auto& client = entry.second;  // not a structured binding: clang 14 cannot capture those
    client.subscriptions.ForEachSubscriptionOf(channel_id, [&](std::uint32_t subscription) {
      EncodeMessageData(subscription, static_cast<std::uint64_t>(receive_time_ns), data, &frame_);
      if (client.connection->SendBinary(frame_)) {
        ++frames_sent_;
      } else {
        ++frames_dropped_;
      }
    });
  }
}

std::uint32_t FoxgloveBridge::AdvertiseTopic(std::string_view topic, std::string_view robot_id,
                                             const google::protobuf::Descriptor* schema) {
  const ChannelAdvert& advert =
      channels_.Add(std::string(topic), std::string(robot_id), std::string(schema->full_name()),
                    SchemaBase64(schema));
  SendToEveryClient(AdvertiseJson({&advert, 1}));
  return advert.id;
}

const std::string& FoxgloveBridge::SchemaBase64(const google::protobuf::Descriptor* schema) {
  const auto found = schema_base64_by_name_.find(schema->full_name());
  if (found != schema_base64_by_name_.end()) return found->second;
  return schema_base64_by_name_[schema->full_name()] =
             Base64Encode(telemetry::FileDescriptorSetBytes(schema));
}

void FoxgloveBridge::NoteRobot(std::string_view robot_id, std::int64_t receive_time_ns) {
  const auto found = std::find_if(robots_.begin(), robots_.end(),
                                  [&](const Robot& robot) { return robot.id == robot_id; });
  if (found != robots_.end()) {
    found->last_message_ns = std::max(found->last_message_ns, receive_time_ns);
    return;
  }
  robots_.push_back({std::string(robot_id), receive_time_ns});
  logging::Get("foxglove")->info("robot '{}' appeared", robot_id);
  if (!options_.arm) return;
  const std::string name = RobotDescriptionParameter(robot_id);
  if (std::none_of(parameters_.begin(), parameters_.end(),
                   [&](const Parameter& parameter) { return parameter.first == name; })) {
    parameters_.emplace_back(name, RobotDescriptionUrdf(*options_.arm, robot_id));
  }
}

std::vector<std::string> FoxgloveBridge::ExpireSilentRobots(std::int64_t now_ns,
                                                            std::int64_t silence_ns) {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> expired;
  for (const Robot& robot : robots_) {
    if (now_ns - robot.last_message_ns <= silence_ns) continue;
    expired.push_back(robot.id);
    const std::vector<std::uint32_t> removed = channels_.RemoveRobot(robot.id);
    for (auto& [id, client] : clients_) {
      for (const std::uint32_t channel : removed) client.subscriptions.RemoveChannel(channel);
    }
    if (!removed.empty()) SendToEveryClient(UnadvertiseJson(removed));
    logging::Get("foxglove")
        ->info("robot '{}' silent; its {} channels unadvertised", robot.id, removed.size());
  }
  std::erase_if(robots_, [&](const Robot& robot) {
    return std::find(expired.begin(), expired.end(), robot.id) != expired.end();
  });
  return expired;
}

void FoxgloveBridge::SendToEveryClient(const std::string& text) {
  for (auto& [id, client] : clients_) {
    // A client that misses an (un)advertisement would be wrong from then on: drop it instead.
    if (!client.connection->SendText(text)) {
      client.connection->Close("too slow: lost a channel update; reconnect");
    }
  }
}

BridgeCounters FoxgloveBridge::counters() const {
  const std::lock_guard lock(mutex_);
  return {.clients = clients_.size(),
          .channels = channels_.size(),
          .messages_in = messages_in_,
          .frames_sent = frames_sent_,
          .frames_dropped = frames_dropped_};
}

}  // namespace handpick::foxglove_bridge
