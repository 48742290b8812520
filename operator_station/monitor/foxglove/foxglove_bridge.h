// The Foxglove live view's core: the channels seen on DDS, the connected Foxglove clients and
// their subscriptions, wired to a web::WebServer endpoint speaking foxglove.websocket.v1.
// Thread model: Publish() and ExpireSilentRobots() run on the DDS thread, the handlers on the
// web server's I/O thread; one mutex guards the state and is never held across socket I/O
// (sends only queue), so the DDS side never waits on a client.
#pragma once

#include <google/protobuf/descriptor.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "operator_station/monitor/foxglove/channel_registry.h"
#include "operator_station/monitor/foxglove/client_subscriptions.h"
#include "operator_station/monitor/foxglove/foxglove_protocol.h"
#include "shared/kinematics/arm_model.h"
#include "shared/web/web_server.h"

namespace handpick::foxglove_bridge {

struct BridgeOptions {
  std::string server_name = "handpick";
  // When set, each robot gets a "/<robot>/robot_description" URDF parameter of this arm.
  std::optional<kinematics::ArmModel> arm{};
};

// Running totals for the status line.
struct BridgeCounters {
  std::size_t clients = 0;
  std::size_t channels = 0;
  std::uint64_t messages_in = 0;     // Publish() calls
  std::uint64_t frames_sent = 0;     // message-data frames queued to clients
  std::uint64_t frames_dropped = 0;  // frames a client's full queue refused
};

class FoxgloveBridge {
 public:
  explicit FoxgloveBridge(BridgeOptions options);
  FoxgloveBridge(const FoxgloveBridge&) = delete;
  FoxgloveBridge& operator=(const FoxgloveBridge&) = delete;

  // The endpoint's handlers (subprotocol foxglove.websocket.v1), bound to this bridge, which
  // must outlive the server.
  web::WebSocketHandlers Handlers();

  // One serialized protobuf `data` of type `schema` on `topic` ("/arm1/joint_state") from
  // `robot_id`, received at `receive_time_ns` (Unix epoch). A new topic is advertised to every
  // client first; then the data goes to each client subscribed to it.
  void Publish(std::string_view topic, std::string_view robot_id,
               const google::protobuf::Descriptor* schema, std::int64_t receive_time_ns,
               std::string_view data);
  // Unadvertises the channels of every robot with no message for more than `silence_ns`
  // before `now_ns`; returns the robots removed. They reappear with their next message.
  std::vector<std::string> ExpireSilentRobots(std::int64_t now_ns, std::int64_t silence_ns);

  BridgeCounters counters() const;

 private:
  struct Client {
    web::ClientPtr connection;
    ClientSubscriptions subscriptions;
  };
  struct Robot {
    std::string id;
    std::int64_t last_message_ns = 0;
  };

  void OnOpen(const web::ClientPtr& connection);
  void OnText(const web::ClientPtr& connection, std::string_view text);
  void OnClose(const web::ClientPtr& connection);
  void Subscribe(Client& client, const ClientRequest& request);
  void Unsubscribe(Client& client, const ClientRequest& request);
  void SendParameters(Client& client, const ClientRequest& request);
  std::uint32_t AdvertiseTopic(std::string_view topic, std::string_view robot_id,
                               const google::protobuf::Descriptor* schema);
  void NoteRobot(std::string_view robot_id, std::int64_t receive_time_ns);
  void SendToEveryClient(const std::string& text);
  void Fanout(std::uint32_t channel_id, std::int64_t receive_time_ns, std::string_view data);
  const std::string& SchemaBase64(const google::protobuf::Descriptor* schema);

  const BridgeOptions options_;
  const std::string session_id_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, Client> clients_;
  ChannelRegistry channels_;
  std::map<std::string, std::string, std::less<>> schema_base64_by_name_;
  std::vector<Parameter> parameters_;
  std::vector<Robot> robots_;
  std::string frame_;  // reused message-data frame
  std::uint64_t messages_in_ = 0;
  std::uint64_t frames_sent_ = 0;
  std::uint64_t frames_dropped_ = 0;
};

}  // namespace handpick::foxglove_bridge
