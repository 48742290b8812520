// FoxgloveBridge with recording fake clients: what a client is sent on connect, on a new
// channel, after subscribing and unsubscribing, for parameters, bad requests and silent robots,
// and that a client that refuses messages does not stop the others.
#include "operator_station/monitor/foxglove/foxglove_bridge.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "handpick/telemetry/robot.pb.h"
#include "shared/config/config_loader.h"
#include "tests/operator_station/monitor/foxglove/fake_client.h"

namespace handpick::foxglove_bridge {
namespace {

using nlohmann::json;
using testing::FakeClient;

constexpr std::int64_t kSecondNs = 1'000'000'000;

class FoxgloveBridgeTest : public ::testing::Test {
 protected:
  FoxgloveBridgeTest()
      : bridge_(BridgeOptions{
            .server_name = "test",
            .arm = kinematics::ArmModel::FromConfig(config::LoadRobotConfig({}).arm())}),
        handlers_(bridge_.Handlers()) {}

  std::shared_ptr<FakeClient> Connect(std::uint64_t id) {
    auto client = std::make_shared<FakeClient>(id);
    handlers_.on_open(client);
    return client;
  }
  void Request(const std::shared_ptr<FakeClient>& client, const json& message) {
    handlers_.on_text(client, message.dump());
  }
  void PublishJointState(std::string_view robot, std::int64_t time_ns, std::string_view data) {
    bridge_.Publish(std::string("/") + std::string(robot) + "/joint_state", robot,
                    telemetry::JointState::descriptor(), time_ns, data);
  }
  static json LastText(const FakeClient& client) { return json::parse(client.texts().back()); }

  FoxgloveBridge bridge_;
  web::WebSocketHandlers handlers_;
};

TEST_F(FoxgloveBridgeTest, ConnectSendsServerInfoThenKnownChannels) {
  EXPECT_EQ(handlers_.subprotocol, "foxglove.websocket.v1");
  const auto early = Connect(1);
  ASSERT_EQ(early->texts().size(), 1u) << "no channels yet: serverInfo only";
  EXPECT_EQ(LastText(*early)["op"], "serverInfo");
  EXPECT_EQ(LastText(*early)["capabilities"], json::array({"parameters"}));
  PublishJointState("arm1", kSecondNs, "x");
  const json advertised = LastText(*early);
  EXPECT_EQ(advertised["op"], "advertise");
  EXPECT_EQ(advertised["channels"][0]["topic"], "/arm1/joint_state");
  EXPECT_EQ(advertised["channels"][0]["schemaName"], "handpick.telemetry.JointState");
  EXPECT_FALSE(advertised["channels"][0]["schema"].get<std::string>().empty());
  const auto late = Connect(2);
  ASSERT_EQ(late->texts().size(), 2u);
  EXPECT_EQ(LastText(*late)["channels"][0]["id"], advertised["channels"][0]["id"]);
  EXPECT_EQ(bridge_.counters().clients, 2u);
  EXPECT_EQ(bridge_.counters().channels, 1u);
}

TEST_F(FoxgloveBridgeTest, SubscribedClientGetsFramesWithItsSubscriptionId) {
  const auto client = Connect(1);
  PublishJointState("arm1", kSecondNs, "first");
  const int channel = LastText(*client)["channels"][0]["id"];
  Request(client, {{"op", "subscribe"}, {"subscriptions", {{{"id", 7}, {"channelId", channel}}}}});
  PublishJointState("arm1", 2 * kSecondNs, "second");
  ASSERT_EQ(client->binaries().size(), 1u) << "only messages after the subscription";
  std::string expected;
  EncodeMessageData(7, 2 * kSecondNs, "second", &expected);
  EXPECT_EQ(client->binaries()[0], expected);
  Request(client, {{"op", "unsubscribe"}, {"subscriptionIds", {7}}});
  PublishJointState("arm1", 3 * kSecondNs, "third");
  EXPECT_EQ(client->binaries().size(), 1u);
  EXPECT_EQ(bridge_.counters().messages_in, 3u);
  EXPECT_EQ(bridge_.counters().frames_sent, 1u);
}

TEST_F(FoxgloveBridgeTest, AFullClientDropsFramesWhileOthersReceiveAll) {
  const auto slow = Connect(1);
  const auto fast = Connect(2);
  PublishJointState("arm1", kSecondNs, "a");
  const int channel = LastText(*fast)["channels"][0]["id"];
  for (const auto& client : {slow, fast}) {
    Request(client,
            {{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channel}}}}});
  }
  slow->set_full(true);
  for (int i = 0; i < 100; ++i) PublishJointState("arm1", (2 + i) * kSecondNs, "b");
  EXPECT_EQ(fast->binaries().size(), 100u);
  EXPECT_TRUE(slow->binaries().empty());
  EXPECT_EQ(bridge_.counters().frames_dropped, 100u);
  PublishJointState("arm2", kSecondNs, "c");  // its advertisement cannot reach the slow client
  EXPECT_NE(slow->close_reason().find("too slow"), std::string::npos);
  EXPECT_TRUE(fast->close_reason().empty());
}

TEST_F(FoxgloveBridgeTest, RefusesUnknownChannelsDuplicateIdsAndBadRequests) {
  const auto client = Connect(1);
  Request(client, {{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", 99}}}}});
  EXPECT_EQ(LastText(*client)["op"], "status");
  EXPECT_NE(LastText(*client)["message"].get<std::string>().find("channel 99"), std::string::npos);
  PublishJointState("arm1", kSecondNs, "a");
  const int channel = LastText(*client)["channels"][0]["id"];
  Request(client, {{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channel}}}}});
  Request(client, {{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channel}}}}});
  EXPECT_NE(LastText(*client)["message"].get<std::string>().find("already in use"),
            std::string::npos);
  handlers_.on_text(client, "{nope");
  EXPECT_EQ(LastText(*client)["level"], 2);
  Request(client, {{"op", "setParameters"}, {"parameters", json::array()}});
  EXPECT_EQ(LastText(*client)["level"], 1);
  PublishJointState("arm1", 2 * kSecondNs, "b");
  EXPECT_EQ(client->binaries().size(), 1u) << "the duplicate did not double the stream";
}

TEST_F(FoxgloveBridgeTest, AnswersRobotDescriptionParameterOfEachRobot) {
  const auto client = Connect(1);
  PublishJointState("arm1", kSecondNs, "a");
  Request(client,
          {{"op", "getParameters"}, {"parameterNames", {"/arm1/robot_description"}}, {"id", "q1"}});
  const json values = LastText(*client);
  EXPECT_EQ(values["op"], "parameterValues");
  EXPECT_EQ(values["id"], "q1");
  ASSERT_EQ(values["parameters"].size(), 1u);
  EXPECT_NE(values["parameters"][0]["value"].get<std::string>().find("<robot name=\"arm1\">"),
            std::string::npos);
  Request(client, {{"op", "getParameters"}, {"parameterNames", {"/arm9/robot_description"}}});
  EXPECT_TRUE(LastText(*client)["parameters"].empty());
}

TEST_F(FoxgloveBridgeTest, SilentRobotIsUnadvertisedAndComesBackWithNewIds) {
  const auto client = Connect(1);
  PublishJointState("arm1", kSecondNs, "a");
  PublishJointState("arm2", kSecondNs, "a");
  const int old_channel = LastText(*client)["channels"][0]["id"];
  PublishJointState("arm1", 20 * kSecondNs, "a");
  EXPECT_TRUE(bridge_.ExpireSilentRobots(10 * kSecondNs, 10 * kSecondNs).empty());
  EXPECT_EQ(bridge_.ExpireSilentRobots(25 * kSecondNs, 10 * kSecondNs),
            std::vector<std::string>{"arm2"});
  EXPECT_EQ(LastText(*client)["op"], "unadvertise");
  EXPECT_EQ(LastText(*client)["channelIds"], json::array({old_channel}));
  EXPECT_EQ(bridge_.counters().channels, 1u);
  PublishJointState("arm2", 26 * kSecondNs, "a");
  EXPECT_EQ(LastText(*client)["op"], "advertise");
  EXPECT_GT(LastText(*client)["channels"][0]["id"].get<int>(), old_channel);
}

TEST_F(FoxgloveBridgeTest, ClosedClientIsForgotten) {
  const auto client = Connect(1);
  handlers_.on_close(client);
  EXPECT_EQ(bridge_.counters().clients, 0u);
  PublishJointState("arm1", kSecondNs, "a");
  EXPECT_EQ(client->texts().size(), 1u) << "no advertise to a closed client";
}

}  // namespace
}  // namespace handpick::foxglove_bridge
