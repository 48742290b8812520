// The pure foxglove.websocket.v1 pieces: JSON messages, the binary frame, request parsing,
// base64, the channel registry and a client's subscriptions.
#include "operator_station/monitor/foxglove/foxglove_protocol.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "operator_station/monitor/foxglove/base64.h"
#include "operator_station/monitor/foxglove/channel_registry.h"
#include "operator_station/monitor/foxglove/client_subscriptions.h"

namespace handpick::foxglove_bridge {
namespace {

using nlohmann::json;
using Kind = ClientRequest::Kind;

TEST(Base64Test, MatchesRfc4648Vectors) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64Encode(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(FoxgloveProtocolTest, ServerInfoNamesCapabilitiesAndProtobuf) {
  const std::vector<std::string> capabilities = {"parameters"};
  const json info = json::parse(ServerInfoJson("handpick", capabilities, "s1"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "handpick");
  EXPECT_EQ(info["capabilities"], json::array({"parameters"}));
  EXPECT_EQ(info["supportedEncodings"], json::array({"protobuf"}));
  EXPECT_EQ(info["sessionId"], "s1");
}

TEST(FoxgloveProtocolTest, AdvertiseListsEveryChannelAsProtobuf) {
  const std::vector<ChannelAdvert> channels = {{3, "/arm1/joint_state", "a.B", "QUJD"},
                                               {4, "/arm1/tf", "foxglove.FrameTransforms", "RA=="}};
  const json advertise = json::parse(AdvertiseJson(channels));
  EXPECT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), 2u);
  const json& first = advertise["channels"][0];
  EXPECT_EQ(first["id"], 3);
  EXPECT_EQ(first["topic"], "/arm1/joint_state");
  EXPECT_EQ(first["encoding"], "protobuf");
  EXPECT_EQ(first["schemaName"], "a.B");
  EXPECT_EQ(first["schema"], "QUJD");
  EXPECT_EQ(advertise["channels"][1]["id"], 4);
}

TEST(FoxgloveProtocolTest, UnadvertiseStatusAndParameterValues) {
  const std::vector<std::uint32_t> ids = {5, 7};
  EXPECT_EQ(json::parse(UnadvertiseJson(ids))["channelIds"], json::array({5, 7}));
  const json status = json::parse(StatusJson(StatusLevel::kWarning, "careful"));
  EXPECT_EQ(status["op"], "status");
  EXPECT_EQ(status["level"], 1);
  EXPECT_EQ(status["message"], "careful");
  const std::vector<Parameter> parameters = {{"/arm1/robot_description", "<robot/>"}};
  const json values = json::parse(ParameterValuesJson(parameters, "req-1"));
  EXPECT_EQ(values["op"], "parameterValues");
  EXPECT_EQ(values["id"], "req-1");
  EXPECT_EQ(values["parameters"][0]["name"], "/arm1/robot_description");
  EXPECT_EQ(values["parameters"][0]["value"], "<robot/>");
  EXPECT_FALSE(json::parse(ParameterValuesJson(parameters, "")).contains("id"));
}

TEST(FoxgloveProtocolTest, MessageDataIsOpcodeIdTimeLittleEndianThenPayload) {
  std::string frame = "stale contents";
  EncodeMessageData(0x01020304u, 0x1122334455667788ull, "PB", &frame);
  const std::string expected("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11PB", 15);
  EXPECT_EQ(frame, expected);
  EXPECT_EQ(frame.size(), kMessageDataHeaderBytes + 2);
}

TEST(FoxgloveProtocolTest, ParsesSubscribeAndUnsubscribe) {
  const ClientRequest subscribe = ParseClientRequest(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":9,"channelId":4}]})");
  ASSERT_EQ(subscribe.kind, Kind::kSubscribe) << subscribe.error;
  ASSERT_EQ(subscribe.subscriptions.size(), 2u);
  EXPECT_EQ(subscribe.subscriptions[1].id, 9u);
  EXPECT_EQ(subscribe.subscriptions[1].channel_id, 4u);
  const ClientRequest unsubscribe =
      ParseClientRequest(R"({"op":"unsubscribe","subscriptionIds":[0,9]})");
  ASSERT_EQ(unsubscribe.kind, Kind::kUnsubscribe);
  EXPECT_EQ(unsubscribe.subscription_ids, (std::vector<std::uint32_t>{0, 9}));
}

TEST(FoxgloveProtocolTest, ParsesGetParametersWithAndWithoutId) {
  const ClientRequest named = ParseClientRequest(
      R"({"op":"getParameters","parameterNames":["/arm1/robot_description"],"id":"x"})");
  ASSERT_EQ(named.kind, Kind::kGetParameters);
  EXPECT_EQ(named.parameter_names, std::vector<std::string>{"/arm1/robot_description"});
  EXPECT_EQ(named.request_id, "x");
  const ClientRequest all = ParseClientRequest(R"({"op":"getParameters","parameterNames":[]})");
  EXPECT_TRUE(all.parameter_names.empty());
  EXPECT_TRUE(all.request_id.empty());
}

TEST(FoxgloveProtocolTest, RejectsMalformedRequestsWithAReason) {
  EXPECT_EQ(ParseClientRequest("not json").kind, Kind::kInvalid);
  EXPECT_EQ(ParseClientRequest("[1,2]").error, "not a JSON object");
  EXPECT_EQ(ParseClientRequest(R"({"subscriptions":[]})").error, "no \"op\" string");
  const ClientRequest missing = ParseClientRequest(R"({"op":"subscribe"})");
  EXPECT_EQ(missing.kind, Kind::kInvalid);
  EXPECT_NE(missing.error.find("subscribe"), std::string::npos);
  const ClientRequest negative =
      ParseClientRequest(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":3}]})");
  EXPECT_EQ(negative.kind, Kind::kInvalid);
  EXPECT_TRUE(negative.subscriptions.empty());
  const ClientRequest too_big =
      ParseClientRequest(R"({"op":"unsubscribe","subscriptionIds":[4294967296]})");
  EXPECT_EQ(too_big.kind, Kind::kInvalid);
}

TEST(FoxgloveProtocolTest, KnownButUnsupportedOpsAreFlagged) {
  const ClientRequest request = ParseClientRequest(R"({"op":"setParameters","parameters":[]})");
  EXPECT_EQ(request.kind, Kind::kUnsupported);
  EXPECT_EQ(request.op, "setParameters");
}

TEST(ChannelRegistryTest, NumbersChannelsAndRemovesThemByRobot) {
  ChannelRegistry registry;
  EXPECT_EQ(registry.Add("/a/joint_state", "a", "S", "x").id, 1u);
  EXPECT_EQ(registry.Add("/b/joint_state", "b", "S", "x").id, 2u);
  EXPECT_EQ(registry.Add("/a/tf", "a", "T", "y").id, 3u);
  EXPECT_EQ(registry.Find("/a/tf"), 3u);
  EXPECT_EQ(registry.Find("/c/tf"), std::nullopt);
  EXPECT_EQ(registry.RemoveRobot("a"), (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(registry.Find("/a/tf"), std::nullopt);
  EXPECT_FALSE(registry.Contains(1));
  ASSERT_EQ(registry.All().size(), 1u);
  EXPECT_EQ(registry.All()[0].topic, "/b/joint_state");
  EXPECT_EQ(registry.Add("/a/tf", "a", "T", "y").id, 4u) << "ids are never reused";
}

TEST(ClientSubscriptionsTest, SubscribesUnsubscribesAndRefusesDuplicateIds) {
  ClientSubscriptions subscriptions;
  EXPECT_EQ(subscriptions.Subscribe(1, 10), "");
  EXPECT_EQ(subscriptions.Subscribe(2, 10), "");
  EXPECT_EQ(subscriptions.Subscribe(3, 11), "");
  EXPECT_NE(subscriptions.Subscribe(1, 11).find("already in use"), std::string::npos);
  std::vector<std::uint32_t> of_ten;
  subscriptions.ForEachSubscriptionOf(10, [&](std::uint32_t id) { of_ten.push_back(id); });
  EXPECT_EQ(of_ten, (std::vector<std::uint32_t>{1, 2}));
  EXPECT_TRUE(subscriptions.Unsubscribe(2));
  EXPECT_FALSE(subscriptions.Unsubscribe(2));
  subscriptions.RemoveChannel(11);
  EXPECT_EQ(subscriptions.size(), 1u);
}

}  // namespace
}  // namespace handpick::foxglove_bridge
