// The foxglove.websocket.v1 messages handpick's live view speaks, as pure encoders and a
// parser (no sockets): server JSON messages, the binary message-data frame, and the client's
// requests. Spec: github.com/foxglove/ws-protocol docs/spec.md.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace handpick::foxglove_bridge {

inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";
inline constexpr std::uint8_t kMessageDataOpcode = 1;
// Bytes before the payload of a message-data frame: opcode, subscription id, timestamp.
inline constexpr std::size_t kMessageDataHeaderBytes = 1 + 4 + 8;

// One advertised channel (a topic with its protobuf schema).
struct ChannelAdvert {
  std::uint32_t id = 0;
  std::string topic;          // "/arm1/joint_state"
  std::string schema_name;    // "handpick.telemetry.JointState"
  std::string schema_base64;  // base64 of the FileDescriptorSet
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

// A string parameter (name, value), e.g. ("/arm1/robot_description", "<robot ...>").
using Parameter = std::pair<std::string, std::string>;

std::string ServerInfoJson(std::string_view server_name, std::span<const std::string> capabilities,
                           std::string_view session_id);
std::string AdvertiseJson(std::span<const ChannelAdvert> channels);
std::string UnadvertiseJson(std::span<const std::uint32_t> channel_ids);
std::string StatusJson(StatusLevel level, std::string_view message);
// `request_id` empty = an unsolicited update (no "id" field).
std::string ParameterValuesJson(std::span<const Parameter> parameters, std::string_view request_id);

// Writes the binary message-data frame into `out` (replacing its contents, reusing its
// capacity): opcode 1, subscription id (u32 LE), receive time ns (u64 LE), payload.
void EncodeMessageData(std::uint32_t subscription_id, std::uint64_t receive_time_ns,
                       std::string_view payload, std::string* out);

// What a client asked for in one text message.
struct ClientRequest {
  enum class Kind {
    kSubscribe,
    kUnsubscribe,
    kGetParameters,
    kUnsupported,  // a valid op this server does not implement (ignored with a status)
    kInvalid,      // not JSON, no "op", or malformed fields (see error)
  };
  struct Subscription {
    std::uint32_t id = 0;
    std::uint32_t channel_id = 0;
  };
  Kind kind = Kind::kInvalid;
  std::string op;
  std::vector<Subscription> subscriptions;      // kSubscribe
  std::vector<std::uint32_t> subscription_ids;  // kUnsubscribe
  std::vector<std::string> parameter_names;     // kGetParameters (empty = all)
  std::string request_id;                       // kGetParameters "id", may be empty
  std::string error;                            // kInvalid: what was wrong
};

ClientRequest ParseClientRequest(std::string_view text);

}  // namespace handpick::foxglove_bridge
