// The console served in-process on a test DDS domain, driven by a plain WebSocket client:
// hello then snapshots at the configured rate, DDS samples in the snapshots, commands to the
// sink, a read-only dashboard that refuses every command, and the access rules: a foreign or
// missing Origin, a missing or wrong token are refused before anything reaches the sink.
#include "operator_station/console/console_service.h"

#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <thread>

#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/web_test_client.h"

namespace handpick::console {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using web::testing::HttpCall;
using web::testing::TryUpgrade;
using web::testing::WsHandshake;
using web::testing::WsTestClient;
namespace http = boost::beast::http;

constexpr const char* kToken = "0123456789abcdef0123456789abcdef";
const std::string kWsPath = std::string("/ws?token=") + kToken;

class ConsoleServiceTest : public ::testing::Test {
 protected:
  void StartConsole(int test_case, bool read_only) {
    participant_ = std::make_unique<dds::Participant>(
        dds::MakeParticipant(testing::LoopbackFlags(testing::TestDomain(test_case))));
    ConsoleOptions options;
    options.port = 0;
    options.read_only = read_only;
    options.robot_id = "console-test";
    options.access.token = kToken;
    options.source_state = source_state_;
    service_ =
        std::make_unique<ConsoleService>(*participant_, options, [this](const ConsoleCommand& c) {
          ++sink_calls_;
          last_name_ = c.name;
          return CommandReply{true, c.name + " queued"};
        });
    service_->Start();
  }

  // The next message of `type` within `timeout`.
  static std::optional<json> Next(WsTestClient& client, const std::string& type,
                                  std::chrono::milliseconds timeout = 5s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto text = client.Read(Remaining(deadline));
      if (!text) return std::nullopt;
      json message = json::parse(*text);
      if (message["type"] == type) return message;
    }
    return std::nullopt;
  }

  static std::chrono::milliseconds Remaining(std::chrono::steady_clock::time_point deadline) {
    return std::max(std::chrono::duration_cast<std::chrono::milliseconds>(
                        deadline - std::chrono::steady_clock::now()),
                    1ms);
  }

  std::function<std::string()> source_state_;  // set before StartConsole
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<ConsoleService> service_;
  std::atomic<int> sink_calls_{0};
  std::string last_name_;
};

TEST_F(ConsoleServiceTest, HelloThenSnapshotsAtLeastTenTimesASecond) {
  StartConsole(0, false);
  WsTestClient client(service_->port(), kWsPath);
  const auto hello = Next(client, "hello");
  ASSERT_TRUE(hello);
  EXPECT_FALSE((*hello)["read_only"]);
  EXPECT_EQ((*hello)["geometry"]["box_size_mm"][0], 235.0);
  ASSERT_TRUE(Next(client, "state"));
  const auto start = std::chrono::steady_clock::now();
  int states = 0;
  while (std::chrono::steady_clock::now() - start < 2s) {
    const auto text = client.Read(Remaining(start + 2s));
    if (!text) break;
    if (json::parse(*text)["type"] == "state") ++states;
  }
  EXPECT_GE(states, 20) << "fewer than 10 snapshots a second";  // 20 Hz configured
  EXPECT_LE(states, 50);
}

TEST_F(ConsoleServiceTest, RobotStatusOnTheDomainAppearsInTheSnapshot) {
  StartConsole(1, false);
  dds::Writer<handpick_RobotStatus> writer(*participant_);
  handpick_RobotStatus status = dds::MakeSample<handpick_RobotStatus>("console-test");
  status.mode = handpick_MODE_DROP;
  status.fruit_count = 3;
  WsTestClient client(service_->port(), kWsPath);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  std::optional<json> state;
  while (std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(writer.Write(status).ok());
    state = Next(client, "state", 1s);
    if (state && (*state)["robot"]["seen"] == true) break;
  }
  ASSERT_TRUE(state && (*state)["robot"]["seen"] == true) << "the status never reached the console";
  EXPECT_EQ((*state)["robot"]["mode"], "DROP");
  EXPECT_EQ((*state)["harvest"]["fruit_count"], 3);
  const auto state_reply =
      HttpCall(service_->port(), http::verb::get, std::string("/state?token=") + kToken);
  EXPECT_EQ(state_reply.status, 200);
  EXPECT_EQ(json::parse(state_reply.body)["robot"]["mode"], "DROP");
  const auto without_token = HttpCall(service_->port(), http::verb::get, "/state");
  EXPECT_EQ(without_token.status, 401) << without_token.body;
}

TEST_F(ConsoleServiceTest, TheStationsSourceStateIsShownBesideTheHand) {
  source_state_ = [] { return std::string("service lost"); };
  StartConsole(6, false);
  const auto reply =
      HttpCall(service_->port(), http::verb::get, std::string("/state?token=") + kToken);
  ASSERT_EQ(reply.status, 200) << reply.body;
  EXPECT_EQ(json::parse(reply.body)["hand"]["source"], "service lost");
  WsTestClient client(service_->port(), kWsPath);
  const auto state = Next(client, "state");
  ASSERT_TRUE(state);
  EXPECT_EQ((*state)["hand"]["source"], "service lost");
}

TEST_F(ConsoleServiceTest, CommandsReachTheSinkAndAreAnswered) {
  StartConsole(2, false);
  WsTestClient client(service_->port(), kWsPath);
  client.SendText(R"({"type":"command","id":5,"command":"ready"})");
  const auto reply = Next(client, "reply");
  ASSERT_TRUE(reply);
  EXPECT_EQ((*reply)["id"], 5);
  EXPECT_TRUE((*reply)["accepted"]);
  EXPECT_EQ(sink_calls_, 1);
  EXPECT_EQ(last_name_, "ready");
  client.SendText("not json");
  const auto refused = Next(client, "reply");
  ASSERT_TRUE(refused);
  EXPECT_FALSE((*refused)["accepted"]);
  EXPECT_EQ(sink_calls_, 1);
  EXPECT_EQ(service_->counters().commands_refused, 1u);
}

TEST_F(ConsoleServiceTest, ReadOnlyDashboardRefusesEveryCommand) {
  StartConsole(3, true);
  const auto page = HttpCall(service_->port(), http::verb::get, "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.body.find("id=\"estop\""), std::string::npos);
  WsTestClient client(service_->port(), kWsPath);
  const auto hello = Next(client, "hello");
  ASSERT_TRUE(hello);
  EXPECT_TRUE((*hello)["read_only"]);
  client.SendText(R"({"type":"command","id":1,"command":"e-stop"})");
  const auto reply = Next(client, "reply");
  ASSERT_TRUE(reply);
  EXPECT_FALSE((*reply)["accepted"]);
  EXPECT_NE((*reply)["text"].get<std::string>().find("read-only"), std::string::npos);
  EXPECT_EQ(sink_calls_, 0);
  EXPECT_EQ(service_->counters().commands_refused, 1u);
  EXPECT_EQ(service_->counters().commands_accepted, 0u);
}

// Each refused at the upgrade with its reason; none reaches the sink, and the page and a
// correct client are still served.
TEST_F(ConsoleServiceTest, RefusesForeignOriginsAndMissingOrWrongTokens) {
  StartConsole(5, false);
  const std::uint16_t port = service_->port();
  struct Case {
    const char* name;
    std::string path;
    WsHandshake handshake;
    int status;
    const char* reason;
  };
  const std::vector<Case> cases = {
      {"foreign origin", kWsPath, {.origin = "http://evil.example"}, 403, "not this server's"},
      {"no origin", kWsPath, {.origin = ""}, 403, "no Origin"},
      {"rebound name", kWsPath, {.host = "evil.example"}, 403, "not a name of this machine"},
      {"no token", "/ws", {}, 401, "no token"},
      {"wrong token", "/ws?token=ffffffffffffffffffffffffffffffff", {}, 401, "wrong token"},
  };
  for (const Case& c : cases) {
    const auto reply = TryUpgrade(port, c.path, c.handshake);
    EXPECT_EQ(reply.status, c.status) << c.name << ": " << reply.body;
    EXPECT_NE(reply.body.find(c.reason), std::string::npos) << c.name << ": " << reply.body;
  }
  EXPECT_EQ(sink_calls_, 0);
  EXPECT_EQ(HttpCall(port, http::verb::get, "/").status, 200);
  WsTestClient client(port, kWsPath);
  client.SendText(R"({"type":"command","id":7,"command":"e-stop"})");
  const auto reply = Next(client, "reply");
  ASSERT_TRUE(reply);
  EXPECT_TRUE((*reply)["accepted"]);
  EXPECT_EQ(sink_calls_, 1);
}

TEST_F(ConsoleServiceTest, BusyPortIsAClearError) {
  StartConsole(4, false);
  ConsoleOptions options;
  options.port = service_->port();
  ConsoleService second(*participant_, options, nullptr);
  try {
    second.Start();
    FAIL() << "a second console on port " << options.port << " started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(options.port)), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace handpick::console
