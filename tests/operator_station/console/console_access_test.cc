// The console's lock, tried as an attacker would against real processes: robot_server and
// operator_station on a test DDS domain, the console on a free port. Each refused request sends
// an e-stop, so anything that got through would show on the robot's status over DDS; the
// operator's own client then stops the robot, proving the check could fail. Also the TLS-only
// bind beyond loopback, the read-only dashboard's checks, and a station that cannot have TLS
// refusing to start.
#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/dds_test_env.h"
#include "tests/support/process_run.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"
#include "tests/support/web_test_client.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using nlohmann::json;
using web::testing::TryUpgrade;
using web::testing::WsHandshake;
using web::testing::WsTestClient;
namespace http = boost::beast::http;

constexpr const char* kEstop = R"({"type":"command","id":1,"command":"e-stop"})";

// A station with its console on `port` (and `extra` flags); waits for its console URL.
std::unique_ptr<ChildProcess> StartConsoleStation(std::uint32_t domain, int port, std::string& url,
                                                  std::vector<std::string> extra = {}) {
  ForgetConsoleUrl();
  std::vector<std::string> args = {"--config",       NoPickStationConfigFile().string(),
                                   "--duration",     "200",
                                   "--console-port", std::to_string(port)};
  args.insert(args.end(), extra.begin(), extra.end());
  auto station = StartStation(domain, "arm1", args);
  url = WaitForConsoleUrl(30s);
  return station;
}

// The reply to an e-stop sent over an admitted socket, or nullopt.
std::optional<json> SendEstop(WsTestClient& client) {
  client.SendText(kEstop);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto text = client.Read(10s);
    if (!text) return std::nullopt;
    json message = json::parse(*text);
    if (message["type"] == "reply") return message;
  }
  return std::nullopt;
}

bool EverStopped(const RobotObserver& observer) {
  for (const auto& status : observer.Statuses("arm1")) {
    if (status.mode == handpick_MODE_EMERGENCY_STOP) return true;
  }
  return false;
}

class ConsoleAccessTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (station_) Stop(*station_, 10s);
    if (robot_) Stop(*robot_, 10s);
  }
  void StartRobotOn(std::uint32_t domain) {
    robot_ = StartRobot(
        domain, "arm1",
        {"--config", QuickRobotConfigFile().string(), "--state-dir", TestDirectory().string()});
  }
  std::unique_ptr<ChildProcess> robot_;
  std::unique_ptr<ChildProcess> station_;
};

TEST_F(ConsoleAccessTest, OnlyTheOperatorsOwnPageWithThisStartsTokenReachesTheRobot) {
  const std::uint32_t domain = TestDomain(0);
  RobotObserver observer(domain);
  StartRobotOn(domain);
  ASSERT_TRUE(observer.WaitForStatus(
      "arm1", [](const auto&) { return true; }, 60s));
  const int port = FreePort();

  // An earlier start of the station on the same port: its token must not work afterwards.
  std::string old_url;
  station_ = StartConsoleStation(domain, port, old_url);
  ASSERT_FALSE(old_url.empty()) << "the first station wrote no console URL";
  const std::string old_token = TokenOf(old_url);
  ASSERT_EQ(old_token.size(), 32u) << old_url;
  ASSERT_TRUE(Stop(*station_, 10s).has_value());
  std::string url;
  station_ = StartConsoleStation(domain, port, url);
  const std::string token = TokenOf(url);
  ASSERT_EQ(token.size(), 32u) << url;
  ASSERT_NE(token, old_token);

  const std::string good = "/ws?token=" + token;
  struct Case {
    const char* name;
    std::string path;
    WsHandshake handshake;
    int status;
  };
  const std::vector<Case> cases = {
      {"foreign Origin", good, {.origin = "http://evil.example"}, 403},
      {"no Origin", good, {.origin = ""}, 403},
      {"DNS-rebound Host", good, {.host = "evil.example:" + std::to_string(port)}, 403},
      {"no token", "/ws", {}, 401},
      {"wrong token", "/ws?token=00000000000000000000000000000000", {}, 401},
      {"an earlier start's token", "/ws?token=" + old_token, {}, 401},
  };
  for (const Case& c : cases) {
    // A raw upgrade carrying an e-stop right behind it, as a script would send.
    const auto reply = TryUpgrade(port, c.path, c.handshake);
    EXPECT_EQ(reply.status, c.status) << c.name << ": " << reply.body;
    std::cout << c.name << ": " << reply.status << " " << reply.body;
  }
  EXPECT_EQ(web::testing::HttpCall(port, http::verb::get, "/state").status, 401);

  // A flood of bad attempts from four connections at a time while the operator's page sends its
  // e-stop: the flood is slowed down, the operator's command is not.
  std::atomic<bool> flooding{true};
  std::atomic<int> flood_refused{0};
  std::atomic<int> flood_admitted{0};
  std::vector<std::thread> flood;
  for (int t = 0; t < 4; ++t) {
    flood.emplace_back([&] {
      while (flooding) {
        try {
          const auto reply = TryUpgrade(port, "/ws?token=guess", {});
          (reply.status == 101 ? flood_admitted : flood_refused)++;
        } catch (const std::exception&) {
          ++flood_refused;  // the connection was dropped: refused too
        }
      }
    });
  }
  std::this_thread::sleep_for(3s);
  EXPECT_FALSE(EverStopped(observer)) << "a refused request stopped the robot";
  EXPECT_EQ(web::testing::HttpCall(port, http::verb::get, "/").status, 200)
      << "the console stopped serving its page";

  const auto clicked = std::chrono::steady_clock::now();
  WsTestClient operator_page(port, good, WsHandshake{.host = "127.0.0.1:" + std::to_string(port)});
  const auto reply = SendEstop(operator_page);
  const auto answered = std::chrono::steady_clock::now();
  flooding = false;
  for (auto& thread : flood) thread.join();
  ASSERT_TRUE(reply) << "no reply to the operator's e-stop";
  EXPECT_TRUE((*reply)["accepted"]) << reply->dump();
  EXPECT_TRUE(observer.WaitForStatus(
      "arm1", [](const auto& s) { return s.mode == handpick_MODE_EMERGENCY_STOP; }, 10s))
      << "the operator's e-stop did not stop the robot";
  const auto reply_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(answered - clicked).count();
  std::cout << "flood: " << flood_refused << " refused, " << flood_admitted
            << " admitted; the operator's connect + e-stop reply took " << reply_ms
            << " ms meanwhile" << std::endl;
  EXPECT_EQ(flood_admitted, 0);
  EXPECT_GT(flood_refused, 0);
  // The throttle delays the flood by up to 4 s a refusal; the operator's page is never delayed.
  EXPECT_LT(reply_ms, 2000);
}

TEST_F(ConsoleAccessTest, BeyondLoopbackItIsHttpsOnlyWithAToken) {
  const std::uint32_t domain = TestDomain(1);
  StartRobotOn(domain);
  const int port = FreePort();
  std::string url;
  station_ = StartConsoleStation(domain, port, url, {"--console-bind", "0.0.0.0"});
  ASSERT_EQ(url.rfind("https://", 0), 0u) << "console URL: '" << url << "'";
  const std::string token = TokenOf(url);
  ASSERT_EQ(token.size(), 32u) << url;
  const auto plain = web::testing::HttpCall(port, http::verb::get, "/");
  EXPECT_EQ(plain.status, 400);
  EXPECT_NE(plain.body.find("HTTPS only"), std::string::npos) << plain.body;
  EXPECT_EQ(web::testing::HttpsCall(port, http::verb::get, "/").status, 200);
  const std::string host = "127.0.0.1:" + std::to_string(port);
  EXPECT_EQ(TryUpgrade(port, "/ws?token=" + token, {.host = host, .tls = true}).status, 101);
  EXPECT_EQ(TryUpgrade(port, "/ws", {.host = host, .tls = true}).status, 401);
  // The self-signed certificate the station made, with its key readable by the owner only.
  const auto key = std::filesystem::path(std::getenv("STATE_DIRECTORY")) / "tls" / "tls-key.pem";
  ASSERT_TRUE(std::filesystem::exists(key));
  EXPECT_EQ(std::filesystem::status(key).permissions() & std::filesystem::perms::others_read,
            std::filesystem::perms::none);
}

// The read-only dashboard: the Origin checked like the console's; on loopback no token; beyond
// loopback HTTPS with the token of the URL it prints.
TEST_F(ConsoleAccessTest, TheDashboardChecksOriginsAndBeyondLoopbackIsHttpsWithAToken) {
  const std::uint32_t domain = TestDomain(3);
  auto loopback = StartMonitor(domain, {"dashboard", "--port", "0"});
  const auto local_line = loopback->ReadLine(30s);
  ASSERT_TRUE(local_line && local_line->rfind("dashboard: http://127.0.0.1:", 0) == 0)
      << loopback->output();
  const auto local_port =
      static_cast<std::uint16_t>(std::stoi(local_line->substr(local_line->rfind(':') + 1)));
  EXPECT_EQ(TryUpgrade(local_port, "/ws", {}).status, 101);
  EXPECT_EQ(TryUpgrade(local_port, "/ws", {.origin = "http://evil.example"}).status, 403);
  EXPECT_EQ(Stop(*loopback, 10s), 0);

  auto lan = StartMonitor(domain, {"dashboard", "--port", "0", "--bind", "0.0.0.0"});
  const auto lan_line = lan->ReadLine(30s);
  ASSERT_TRUE(lan_line && lan_line->rfind("dashboard: https://", 0) == 0) << lan->output();
  const std::string token = TokenOf(*lan_line);
  ASSERT_EQ(token.size(), 32u) << *lan_line;
  const std::string before_fragment = lan_line->substr(0, lan_line->find("/#token="));
  const auto lan_port =
      static_cast<std::uint16_t>(std::stoi(before_fragment.substr(before_fragment.rfind(':') + 1)));
  const std::string host = "127.0.0.1:" + std::to_string(lan_port);
  EXPECT_EQ(web::testing::HttpCall(lan_port, http::verb::get, "/").status, 400);
  EXPECT_EQ(TryUpgrade(lan_port, "/ws", {.host = host, .tls = true}).status, 401);
  EXPECT_EQ(TryUpgrade(lan_port, "/ws?token=" + token, {.host = host, .tls = true}).status, 101);
  EXPECT_EQ(Stop(*lan, 10s), 0);
}

TEST_F(ConsoleAccessTest, AStationThatCannotHaveTlsRefusesToStartAndSaysWhy) {
  const std::uint32_t domain = TestDomain(2);
  const auto config = WriteTestFile(
      "station-bad-tls.pbtxt",
      "web_access { tls_certificate_file: \"/nonexistent/cert.pem\" tls_private_key_file: "
      "\"/nonexistent/key.pem\" }\n");
  const auto result = handpick::testing::RunProcess(
      OperatorStationProgram(),
      WithDds({"--config", config.string(), "--console-port", std::to_string(FreePort()),
               "--console-bind", "0.0.0.0", "--duration", "30"},
              domain),
      60s);
  ASSERT_FALSE(result.timed_out) << "the station started with a certificate it cannot load";
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("/nonexistent/cert.pem"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("--console-bind 0.0.0.0"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace handpick::system_testing
