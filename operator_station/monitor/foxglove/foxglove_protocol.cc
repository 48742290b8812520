#include "operator_station/monitor/foxglove/foxglove_protocol.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace handpick::foxglove_bridge {
namespace {

using nlohmann::json;
using Kind = ClientRequest::Kind;

void AppendLittleEndian(std::uint64_t value, int bytes, std::string* out) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

std::uint32_t ToU32(const json& value) {
  if (!value.is_number_unsigned() || value.get<std::uint64_t>() > UINT32_MAX) {
    throw std::invalid_argument("ids must be unsigned 32-bit integers, got " + value.dump());
  }
  return value.get<std::uint32_t>();
}

void ParseSubscribe(const json& message, ClientRequest* request) {
  for (const json& item : message.at("subscriptions")) {
    request->subscriptions.push_back(
        {.id = ToU32(item.at("id")), .channel_id = ToU32(item.at("channelId"))});
  }
}

void ParseUnsubscribe(const json& message, ClientRequest* request) {
  for (const json& id : message.at("subscriptionIds"))
    request->subscription_ids.push_back(ToU32(id));
}

void ParseGetParameters(const json& message, ClientRequest* request) {
  for (const json& name : message.at("parameterNames")) {
    request->parameter_names.push_back(name.get<std::string>());
  }
  if (message.contains("id")) request->request_id = message.at("id").get<std::string>();
}

// Fills the fields of a request whose op is known; throws json exceptions when malformed.
void ParseKnownOp(const json& message, ClientRequest* request) {
  if (request->op == "subscribe") {
    request->kind = Kind::kSubscribe;
    ParseSubscribe(message, request);
  } else if (request->op == "unsubscribe") {
    request->kind = Kind::kUnsubscribe;
    ParseUnsubscribe(message, request);
  } else if (request->op == "getParameters") {
    request->kind = Kind::kGetParameters;
    ParseGetParameters(message, request);
  } else {
    request->kind = Kind::kUnsupported;
  }
}

}  // namespace

std::string ServerInfoJson(std::string_view server_name, std::span<const std::string> capabilities,
                           std::string_view session_id) {
  return json{{"op", "serverInfo"},           {"name", server_name},
              {"capabilities", capabilities}, {"supportedEncodings", json::array({"protobuf"})},
              {"metadata", json::object()},   {"sessionId", session_id}}
      .dump();
}

std::string AdvertiseJson(std::span<const ChannelAdvert> channels) {
  json list = json::array();
  for (const ChannelAdvert& channel : channels) {
    list.push_back({{"id", channel.id},
                    {"topic", channel.topic},
                    {"encoding", "protobuf"},
                    {"schemaName", channel.schema_name},
                    {"schema", channel.schema_base64},
                    {"schemaEncoding", "protobuf"}});
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string UnadvertiseJson(std::span<const std::uint32_t> channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", channel_ids}}.dump();
}

std::string StatusJson(StatusLevel level, std::string_view message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string ParameterValuesJson(std::span<const Parameter> parameters,
                                std::string_view request_id) {
  json list = json::array();
  for (const auto& [name, value] : parameters) list.push_back({{"name", name}, {"value", value}});
  json message{{"op", "parameterValues"}, {"parameters", std::move(list)}};
  if (!request_id.empty()) message["id"] = request_id;
  return message.dump();
}

void EncodeMessageData(std::uint32_t subscription_id, std::uint64_t receive_time_ns,
                       std::string_view payload, std::string* out) {
  out->clear();
  out->reserve(kMessageDataHeaderBytes + payload.size());
  out->push_back(static_cast<char>(kMessageDataOpcode));
  AppendLittleEndian(subscription_id, 4, out);
  AppendLittleEndian(receive_time_ns, 8, out);
  out->append(payload);
}

ClientRequest ParseClientRequest(std::string_view text) {
  ClientRequest request;
  const json message = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded() || !message.is_object()) {
    request.error = "not a JSON object";
    return request;
  }
  if (!message.contains("op") || !message.at("op").is_string()) {
    request.error = "no \"op\" string";
    return request;
  }
  request.op = message.at("op").get<std::string>();
  try {
    ParseKnownOp(message, &request);
  } catch (const std::exception& error) {  // json::exception or a bad id
    const std::string op = request.op;
    request = ClientRequest{};
    request.op = op;
    request.error = "malformed \"" + op + "\": " + error.what();
  }
  return request;
}

}  // namespace handpick::foxglove_bridge
