// The console served in-process on a test DDS domain, driven by a plain WebSocket client:
// hello then snapshots at the configured rate, DDS samples in the snapshots, commands to the
// sink, and a read-only dashboard that refuses every command.
#include "operator_station/console/console_service.h"

#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <thread>

#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/console/ws_test_client.h"
#include "tests/dds/dds_test_env.h"

namespace handpick::console {
namespace {

using namespace std::chrono_literals;
using console_testing::WsTestClient;
using nlohmann::json;

class ConsoleServiceTest : public ::testing::Test {
 protected:
  void StartConsole(int test_case, bool read_only) {
    participant_ = std::make_unique<dds::Participant>(
        dds::MakeParticipant(testing::LoopbackFlags(testing::TestDomain(test_case))));
    ConsoleOptions options;
    options.port = 0;
    options.read_only = read_only;
    options.robot_id = "console-test";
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
      const auto text = client.ReadText(500ms);
      if (!text) continue;
      json message = json::parse(*text);
      if (message["type"] == type) return message;
    }
    return std::nullopt;
  }

  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<ConsoleService> service_;
  std::atomic<int> sink_calls_{0};
  std::string last_name_;
};

TEST_F(ConsoleServiceTest, HelloThenSnapshotsAtLeastTenTimesASecond) {
  StartConsole(0, false);
  WsTestClient client(service_->port(), "/ws");
  const auto hello = Next(client, "hello");
  ASSERT_TRUE(hello);
  EXPECT_FALSE((*hello)["read_only"]);
  EXPECT_EQ((*hello)["geometry"]["box_size_mm"][0], 235.0);
  ASSERT_TRUE(Next(client, "state"));
  const auto start = std::chrono::steady_clock::now();
  int states = 0;
  while (std::chrono::steady_clock::now() - start < 2s) {
    if (const auto text = client.ReadText(500ms); text && json::parse(*text)["type"] == "state")
      ++states;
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
  WsTestClient client(service_->port(), "/ws");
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
  const auto [code, body] = console_testing::HttpGet(service_->port(), "/state");
  EXPECT_EQ(code, 200);
  EXPECT_EQ(json::parse(body)["robot"]["mode"], "DROP");
}

TEST_F(ConsoleServiceTest, CommandsReachTheSinkAndAreAnswered) {
  StartConsole(2, false);
  WsTestClient client(service_->port(), "/ws");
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
  const auto [code, page] = console_testing::HttpGet(service_->port(), "/");
  EXPECT_EQ(code, 200);
  EXPECT_EQ(page.find("id=\"estop\""), std::string::npos);
  WsTestClient client(service_->port(), "/ws");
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
