// The camera's video through a TURN relay: Debian's coturn (`turnserver`, long-term
// credentials) on this machine, the camera's and the dashboard's configurations naming it in
// their webrtc blocks, and the page in headless Chromium allowed relayed candidates only
// (iceTransportPolicy "relay"), so the only path the video can take is through the relay.
// Checked: the page plays, the candidate pair it used is the relay's, and coturn allocated
// for the configured user.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/camera/camera_rig.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::camera_testing {
namespace {

using namespace std::chrono_literals;

constexpr const char* kTurnServer = "/usr/bin/turnserver";
constexpr const char* kUser = "handpick";
constexpr const char* kCredential = "relay-test-credential";

TEST(CameraTurnTest, TheVideoPlaysThroughTheTurnRelayWhenOnlyRelayedCandidatesAreAllowed) {
  if (access(kTurnServer, X_OK) != 0)
    GTEST_SKIP() << "needs " << kTurnServer << " (apt-get install coturn; deploy/install-deps.sh)";
  if (const auto reason = BrowserUnavailable()) GTEST_SKIP() << *reason;

  // A port of this test process's own, and a relay range after it.
  const int port = 20000 + static_cast<int>(getpid() % 20000);
  // A file, not a pipe: nobody reads coturn's log while the video plays.
  const auto turn_log = system_testing::TestDirectory() / "turnserver.log";
  ChildProcess turn(
      kTurnServer,
      {"-n", "--listening-ip=127.0.0.1", "--relay-ip=127.0.0.1",
       "--listening-port=" + std::to_string(port), "--min-port=" + std::to_string(port + 1),
       "--max-port=" + std::to_string(port + 200), "--lt-cred-mech",
       "--user=" + std::string(kUser) + ":" + kCredential, "--realm=handpick.test", "--no-tls",
       "--no-dtls", "--no-cli", "--allow-loopback-peers", "--log-file=" + turn_log.string(),
       "--simple-log", "--verbose"});
  const std::string webrtc = "webrtc { turn { url: \"turn:127.0.0.1:" + std::to_string(port) +
                             "?transport=udp\" username: \"" + kUser + "\" credential: \"" +
                             kCredential + "\" } }\n";
  const auto camera_config = system_testing::WriteTestFile("turn-camera.pbtxt", webrtc);
  const auto operator_config = system_testing::WriteTestFile("turn-operator.pbtxt", webrtc);

  const std::uint32_t domain = handpick::testing::TestDomain(0);
  auto camera = std::make_unique<ChildProcess>(
      CameraProgram(), system_testing::WithDds({"--test-source", "--config", camera_config.string(),
                                                "--robot-id", "turn1", "--log-level", "warn"},
                                               domain));
  ASSERT_TRUE(WaitForCameraStatus(
      domain, "turn1", [](const auto& s) { return s.state == handpick_CAMERA_STREAMING; }, 20s,
      camera.get()))
      << "handpick-camera with a TURN server configured did not stream";
  Dashboard dashboard = WithPrintedUrl(system_testing::StartMonitor(
      domain,
      {"--config", operator_config.string(), "dashboard", "--port", "0", "--robot-id", "turn1"}));
  ASSERT_FALSE(dashboard.url.empty()) << "the dashboard printed no URL";

  auto browser = StartBrowserScript({"--dashboard", dashboard.url, "--relay", "1"});
  std::string failure;
  const auto relayed = BrowserStep(*browser, "relay", 120s, &failure);
  ASSERT_TRUE(relayed) << failure;
  EXPECT_TRUE((*relayed)["advanced"].get<bool>()) << relayed->dump();
  EXPECT_EQ((*relayed)["policy"], "relay") << relayed->dump();
  EXPECT_EQ((*relayed)["local_candidate_type"], "relay") << relayed->dump();
  for (const auto& type : (*relayed)["gathered"])
    EXPECT_EQ(type, "relay") << "the page gathered a non-relayed candidate: " << relayed->dump();
  EXPECT_GT((*relayed)["bytes_received"].get<double>(), 10'000) << relayed->dump();
  const auto done = BrowserStep(*browser, "done", 30s, &failure);
  ASSERT_TRUE(done) << failure;
  EXPECT_TRUE((*done)["ok"].get<bool>()) << done->dump();

  // coturn's own record: an allocation for the configured user.
  turn.Signal(SIGTERM);
  turn.WaitForExit(10s);
  std::ostringstream log;
  log << std::ifstream(turn_log).rdbuf();
  EXPECT_NE(log.str().find(std::string("user <") + kUser + ">"), std::string::npos)
      << "coturn logged no session of user " << kUser << ":\n"
      << log.str().substr(0, 4000);
  EXPECT_NE(log.str().find("ALLOCATE processed, success"), std::string::npos)
      << log.str().substr(0, 4000);
  std::printf("through TURN: the page played (counter %s -> %s) over a %s/%s pair at %s\n",
              (*relayed)["first_counter"].dump().c_str(),
              (*relayed)["second_counter"].dump().c_str(),
              (*relayed)["local_candidate_type"].get<std::string>().c_str(),
              (*relayed)["remote_candidate_type"].dump().c_str(),
              (*relayed)["local_address"].dump().c_str());
}

}  // namespace
}  // namespace handpick::camera_testing
