// The Foxglove live view as real processes over real DDS on loopback: robot_server (simulated
// arm) driven by a scripted operator_station, handpick-monitor foxglove on a free port, and
// node tests/js/foxglove_check.mjs using the official @foxglove/ws-protocol client. Time
// bounds are generous safety limits for a loaded 2-core CI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tests/support/dds_test_env.h"
#include "tests/support/js_checks.h"
#include "tests/support/system_launch.h"
#include "tests/support/web_test_client.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;

std::string CheckScript() {
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  return std::filesystem::path(source ? source : ".") / "tests/js/foxglove_check.mjs";
}

// Starts handpick-monitor foxglove on a free port and returns its URL from its announcement on
// stdout ("foxglove: ws://127.0.0.1:PORT/", as the dashboard's "dashboard: http://...").
std::optional<std::string> StartFoxglove(std::uint32_t domain,
                                         std::unique_ptr<ChildProcess>* monitor,
                                         std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"foxglove", "--port", "0", "--status-interval", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  *monitor = StartMonitor(domain, args);
  const std::string prefix = "foxglove: ws://127.0.0.1:";
  const std::optional<std::string> line = (*monitor)->ReadLine(30s);
  if (!line || line->rfind(prefix, 0) != 0) return std::nullopt;
  return line->substr(prefix.size() - std::string("ws://127.0.0.1:").size());
}

// Runs the node check to its end; its JSON summary (empty object if it printed none).
nlohmann::json RunCheck(const std::vector<std::string>& args, int* exit_code) {
  ChildProcess node(HANDPICK_NODE_PROGRAM, [&] {
    std::vector<std::string> all = {CheckScript()};
    all.insert(all.end(), args.begin(), args.end());
    return all;
  }());
  std::optional<nlohmann::json> summary;
  while (const auto line = node.ReadLine(150s)) {
    if (!line->empty() && line->front() == '{')
      summary = nlohmann::json::parse(*line, nullptr, false);
  }
  *exit_code = node.WaitForExit(10s).value_or(-1);
  return summary.value_or(nlohmann::json::object());
}

// The tests that drive @foxglove/ws-protocol's client under Node.js.
class FoxgloveClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(HANDPICK_NODE_PROGRAM).empty()) {
      GTEST_SKIP() << "node was not found at configure time; install nodejs (Debian 12: 18)";
    }
    if (const auto reason = handpick::testing::JsChecksUnavailable("@foxglove/ws-protocol")) {
      GTEST_SKIP() << *reason;
    }
  }
};

TEST_F(FoxgloveClientTest, OfficialClientDecodesMovingJointsNextToASlowClient) {
  const std::uint32_t domain = TestDomain(0);
  auto robot = StartRobot(domain, "fox-arm",
                          {"--hardware", "sim", "--config", QuickRobotConfigFile().string()});
  std::unique_ptr<ChildProcess> monitor;
  const auto url = StartFoxglove(domain, &monitor);
  ASSERT_TRUE(url) << "handpick-monitor foxglove printed no ws:// URL";
  // The scripted operator moves the hand among the fruits without picking, for long enough.
  auto station = StartStation(domain, "fox-arm",
                              {"--auto-start", "--duration", "90", "--console-port", "0",
                               "--config", NoPickStationConfigFile().string()});
  int code = -1;
  const nlohmann::json summary = RunCheck(
      {"--url", *url, "--robot", "fox-arm", "--topics",
       "joint_state,robot_status,target_pose,hand_frame,tf", "--seconds", "60", "--slow-client"},
      &code);
  EXPECT_EQ(code, 0) << summary.dump();
  EXPECT_EQ(summary.value("ok", false), true) << summary.dump();
  EXPECT_GT(summary.value("fast_messages_during_slow_3s", 0), 20) << summary.dump();
  EXPECT_GE(summary.value("slow_client_subscriptions", 0), 4) << summary.dump();
  EXPECT_EQ(Stop(*monitor, 10s), 0) << "handpick-monitor foxglove did not stop cleanly";
  station->Signal(SIGTERM);
  EXPECT_EQ(Stop(*robot, 15s), 0);
}

TEST(FoxgloveSessionTest, BusyPortFailsWithAClearMessage) {
  const std::uint32_t domain = TestDomain(1);
  std::unique_ptr<ChildProcess> first;
  const auto url = StartFoxglove(domain, &first);
  ASSERT_TRUE(url);
  const std::string port = std::to_string(std::stoi(url->substr(url->rfind(':') + 1)));
  auto second = StartMonitor(domain, {"foxglove", "--port", port});
  EXPECT_EQ(second->WaitForExit(30s), 1) << "a second server on a busy port must fail";
  EXPECT_EQ(Stop(*first, 10s), 0);
}

TEST(FoxgloveSessionTest, RefusesClientsWithoutTheFoxgloveSubprotocol) {
  const std::uint32_t domain = TestDomain(2);
  std::unique_ptr<ChildProcess> monitor;
  const auto url = StartFoxglove(domain, &monitor);
  ASSERT_TRUE(url);
  const auto port = static_cast<std::uint16_t>(std::stoi(url->substr(url->rfind(':') + 1)));
  EXPECT_THROW(web::testing::WsTestClient(port, "/", "other.v1"), boost::system::system_error);
  web::testing::WsTestClient client(port, "/", "foxglove.websocket.v1");
  const auto info = nlohmann::json::parse(client.Read().value_or("{}"));
  EXPECT_EQ(info.value("op", ""), "serverInfo");
  EXPECT_EQ(Stop(*monitor, 10s), 0);
}

// Programs (no Origin) and the origins of --allow-origin are admitted; other web pages are
// refused at the upgrade, as any site the viewer visits could try.
TEST(FoxgloveSessionTest, AdmitsProgramsAndListedOriginsAndRefusesOtherPages) {
  const std::uint32_t domain = TestDomain(3);
  std::unique_ptr<ChildProcess> monitor;
  const auto url = StartFoxglove(domain, &monitor, {"--allow-origin", "https://app.foxglove.dev"});
  ASSERT_TRUE(url);
  const auto port = static_cast<std::uint16_t>(std::stoi(url->substr(url->rfind(':') + 1)));
  auto attempt = [&](const std::string& origin) {
    web::testing::WsHandshake handshake;
    handshake.subprotocol = "foxglove.websocket.v1";
    handshake.origin = origin;
    return web::testing::TryUpgrade(port, "/", handshake);
  };
  EXPECT_EQ(attempt("").status, 101);
  EXPECT_EQ(attempt("https://app.foxglove.dev").status, 101);
  const auto foreign = attempt("http://evil.example");
  EXPECT_EQ(foreign.status, 403);
  EXPECT_NE(foreign.body.find("evil.example"), std::string::npos) << foreign.body;
  EXPECT_EQ(Stop(*monitor, 10s), 0);
}

}  // namespace
}  // namespace handpick::system_testing
