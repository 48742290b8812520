// The camera's video through a TURN relay: Debian's coturn (`turnserver`, long-term
// credentials) on the operator's host of the two-host link (tests/network's namespaces), the
// camera's and the dashboard's configurations naming it in their webrtc blocks, and the page in
// headless Chromium allowed relayed candidates only (iceTransportPolicy "relay"), so the only
// path the video can take is through the relay. Checked: the page plays, the candidate pair
// it used is the relay's, coturn allocated for the configured user.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/robot_server/camera/two_host_video.h"
#include "tests/support/system_launch.h"

namespace handpick::camera_testing {
namespace {

using namespace std::chrono_literals;

constexpr const char* kTurnServer = "/usr/bin/turnserver";
constexpr const char* kUser = "handpick";
constexpr const char* kCredential = "relay-test-credential";
constexpr int kTurnPort = 3478;  // the namespace is the test's own

TEST(CameraTurnTest, TheVideoPlaysThroughTheTurnRelayWhenOnlyRelayedCandidatesAreAllowed) {
  if (access(kTurnServer, X_OK) != 0)
    GTEST_SKIP() << "needs " << kTurnServer << " (apt-get install coturn; deploy/install-deps.sh)";
  if (const std::string problem = network_testing::NamespaceSupportProblem(); !problem.empty())
    GTEST_SKIP() << problem;
  if (const auto reason = BrowserUnavailable()) GTEST_SKIP() << *reason;

  TwoHostVideo rig(2, "turn1");
  const std::string relay = rig.operator_address();
  // A file, not a pipe: nobody reads coturn's log while the video plays.
  const auto turn_log = system_testing::TestDirectory() / "turnserver.log";
  auto turn = rig.StartOnOperatorHost(
      kTurnServer,
      {"-n", "--listening-ip=" + relay, "--relay-ip=" + relay,
       "--listening-port=" + std::to_string(kTurnPort), "--min-port=49152", "--max-port=49352",
       "--lt-cred-mech", "--user=" + std::string(kUser) + ":" + kCredential,
       "--realm=handpick.test", "--no-tls", "--no-dtls", "--no-cli",
       "--log-file=" + turn_log.string(), "--simple-log", "--verbose"});
  const std::string webrtc = "webrtc { turn { url: \"turn:" + relay + ":" +
                             std::to_string(kTurnPort) + "?transport=udp\" username: \"" + kUser +
                             "\" credential: \"" + kCredential + "\" } }\n";
  ASSERT_NO_THROW(rig.StartCamera(webrtc));
  const auto operator_config = system_testing::WriteTestFile("turn-operator.pbtxt", webrtc);
  Dashboard dashboard = rig.StartDashboard({"--config", operator_config.string()});
  ASSERT_FALSE(dashboard.url.empty()) << "the dashboard printed no URL";

  auto browser = rig.StartBrowser({"--dashboard", dashboard.url, "--relay", "1"});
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
  turn->Signal(SIGTERM);
  turn->WaitForExit(10s);
  std::ostringstream log;
  log << std::ifstream(turn_log).rdbuf();
  EXPECT_NE(log.str().find(std::string("user <") + kUser +
                           ">: incoming packet ALLOCATE processed, success"),
            std::string::npos)
      << "coturn allocated nothing for " << kUser << ":\n"
      << log.str().substr(0, 4000);
  std::printf(
      "through TURN (coturn, relay-only page): counter %s -> %s over a %s/%s pair at %s; "
      "the page received %.0f bytes\n",
      (*relayed)["first_counter"].dump().c_str(), (*relayed)["second_counter"].dump().c_str(),
      (*relayed)["local_candidate_type"].dump().c_str(),
      (*relayed)["remote_candidate_type"].dump().c_str(),
      (*relayed)["local_address"].dump().c_str(), (*relayed)["bytes_received"].get<double>());
}

}  // namespace
}  // namespace handpick::camera_testing
