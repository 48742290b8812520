// The console in a real browser: robot_server (simulated arm) driven by operator_station
// (scripted operator, console on a free port) and watched by handpick-monitor dashboard;
// tests/js/console_browser.mjs drives headless Chromium and reports what the pages did; this
// driver checks the robot's side over DDS. The script also checks the page's layout at 1280x800
// and 390x844 (tests/js/console_layout_checks.mjs). Screenshots go to $HANDPICK_ARTIFACTS_DIR
// (default <build>/artifacts/console/).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "shared/dds/wall_clock.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/js_checks.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"
#include "tests/system/motion_checks.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using nlohmann::json;

constexpr const char* kChromium = "/usr/bin/chromium";
constexpr const char* kNode = "/usr/bin/node";

std::filesystem::path ArtifactsDir() {
  if (const char* dir = std::getenv("HANDPICK_ARTIFACTS_DIR")) return dir;
  const char* build = std::getenv("HANDPICK_BINARY_DIR");
  return std::filesystem::path(build ? build : ".") / "artifacts" / "console";
}

std::string BrowserScript() {
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  return (std::filesystem::path(source ? source : ".") / "tests/js/console_browser.mjs").string();
}

// The dashboard's URL from its "dashboard: http://..." line.
std::string DashboardUrl(ChildProcess& monitor) {
  const std::string prefix = "dashboard: ";
  for (int i = 0; i < 20; ++i) {
    const auto line = monitor.ReadLine(30s);
    if (!line) break;
    if (line->rfind(prefix, 0) == 0) return line->substr(prefix.size());
  }
  return {};
}

// The next line of the browser script whose "step" is `step`.
std::optional<json> Step(ChildProcess& browser, const std::string& step) {
  while (const auto line = ReadJsonLine(browser, 120s)) {
    if ((*line)["step"] == step) return line;
    if ((*line)["step"] == "done") {
      ADD_FAILURE() << "the browser script ended before '" << step << "': " << line->dump();
      return std::nullopt;
    }
  }
  ADD_FAILURE() << "no '" << step << "' from the browser script: " << browser.output();
  return std::nullopt;
}

class ConsoleBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (access(kChromium, X_OK) != 0 || access(kNode, X_OK) != 0) {
      GTEST_SKIP() << "needs " << kChromium << " and " << kNode
                   << " (apt-get install chromium nodejs)";
    }
    if (const auto reason = handpick::testing::JsChecksUnavailable("playwright-core")) {
      GTEST_SKIP() << *reason;
    }
    std::filesystem::create_directories(ArtifactsDir());
  }
};

TEST_F(ConsoleBrowserTest, PagesUpdateDashboardRefusesAndEmergencyStopStopsTheArm) {
  const std::uint32_t domain = TestDomain(0);
  RobotObserver observer(domain);
  auto robot = StartRobot(
      domain, "arm1",
      {"--config", QuickRobotConfigFile().string(), "--state-dir", TestDirectory().string()});
  const int console_port = FreePort();
  ForgetConsoleUrl();
  auto station =
      StartStation(domain, "arm1",
                   {"--config", NoPickStationConfigFile().string(), "--auto-start", "--duration",
                    "150", "--console-port", std::to_string(console_port)});
  auto dashboard = StartMonitor(domain, {"dashboard", "--port", "0", "--robot-id", "arm1"});
  const std::string dashboard_url = DashboardUrl(*dashboard);
  ASSERT_FALSE(dashboard_url.empty()) << dashboard->output();
  ASSERT_TRUE(observer.WaitForStatus(
      "arm1", [](const auto& s) { return s.tracking_on; }, 60s))
      << "the station never switched tracking on";

  const std::string console_url = WaitForConsoleUrl(30s);
  ASSERT_EQ(console_url.rfind("http://127.0.0.1:" + std::to_string(console_port) + "/#token=", 0),
            0u)
      << "the station wrote no console URL with a token: '" << console_url << "'";
  ChildProcess browser(kNode, {BrowserScript(), "--console", console_url, "--dashboard",
                               dashboard_url, "--artifacts", ArtifactsDir().string()});
  const auto console = Step(browser, "console");
  ASSERT_TRUE(console);
  std::cout << "console page: " << console->dump() << std::endl;
  EXPECT_GE((*console)["rate_hz"].get<double>(), 10.0);
  EXPECT_TRUE((*console)["arm_changed"]);
  EXPECT_TRUE((*console)["plot_changed"]);
  EXPECT_TRUE((*console)["joints_changed"]);
  EXPECT_TRUE((*console)["estop_visible"]);
  EXPECT_EQ((*console)["layout"], json::array()) << "the console's layout at 1280 and 390 px";

  const auto refused = Step(browser, "dashboard");
  ASSERT_TRUE(refused);
  std::cout << "dashboard: " << refused->dump() << std::endl;
  EXPECT_EQ((*refused)["controls"], 0);
  EXPECT_TRUE((*refused)["refused"]);
  EXPECT_EQ((*refused)["foreign_page"], "refused") << "a page of another origin with the token";
  EXPECT_EQ((*refused)["layout"], json::array()) << "the dashboard's layout at 1280 and 390 px";
  std::this_thread::sleep_for(500ms);  // a command that got through would have landed by now
  const auto after_dashboard = observer.LatestStatus("arm1");
  ASSERT_TRUE(after_dashboard);
  EXPECT_NE(after_dashboard->mode, handpick_MODE_EMERGENCY_STOP)
      << "the dashboard's e-stop got through";
  EXPECT_TRUE(after_dashboard->tracking_on);
  browser.CloseStdin();  // now the script clicks the console's emergency stop

  const auto clicked = Step(browser, "estop_clicked");
  ASSERT_TRUE(clicked);
  const std::int64_t clicked_us =
      static_cast<std::int64_t>((*clicked)["time_ms"].get<double>() * 1000);
  const auto stopped = observer.WaitForStatus(
      "arm1",
      [](const auto& s) { return s.mode == handpick_MODE_EMERGENCY_STOP && s.estop_latched; }, 10s);
  ASSERT_TRUE(stopped) << "the robot did not enter emergency stop after the click";
  const std::int64_t stopped_us = dds::WallClockMicros();
  std::cout << "e-stop click -> robot status EMERGENCY_STOP seen within "
            << (stopped_us - clicked_us) / 1000 << " ms" << std::endl;
  std::this_thread::sleep_for(300ms);
  const std::int64_t hold_from_us = dds::WallClockMicros();
  ASSERT_TRUE(observer.WaitForJointStates("arm1", hold_from_us, 20, 10s));
  const auto held = observer.JointStates("arm1", hold_from_us);
  EXPECT_LT(MaxDrift(held), 1e-3) << "the arm kept moving after the emergency stop";

  const auto done = Step(browser, "done");
  ASSERT_TRUE(done);
  EXPECT_TRUE((*done)["ok"]) << done->dump(2);
  EXPECT_EQ(browser.WaitForExit(30s), 0);
  for (const char* shot :
       {"console_1280.png", "console_1280_full.png", "console_390.png", "console_390_full.png",
        "dashboard_1280.png", "dashboard_390.png", "console_estop.png", "console_estop_390.png"}) {
    EXPECT_TRUE(std::filesystem::exists(ArtifactsDir() / shot)) << shot;
  }
  Stop(*dashboard, 5s);
  Stop(*station, 10s);
  Stop(*robot, 10s);
}

}  // namespace
}  // namespace handpick::system_testing
