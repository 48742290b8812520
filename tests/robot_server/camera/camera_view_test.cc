// The camera's live video in a real browser: handpick-camera --test-source (stamped test
// pattern, H.264, webrtcbin) with its signalling over real DDS, relayed by operator_station's
// console and by handpick-monitor dashboard to headless Chromium (tests/js/camera_view.mjs), which
// reads each displayed frame's stamp back from the <video>. Checks: the console plays and its frame
// counter advances; a second viewer (the dashboard) plays beside it and is view-only; the
// console survives a page reload and a camera process restart.
#include <gtest/gtest.h>

#include <future>
#include <iostream>

#include "tests/robot_server/camera/camera_rig.h"
#include "tests/support/dds_test_env.h"

namespace handpick::camera_testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

void ExpectPlaying(const json& view, const std::string& what) {
  EXPECT_TRUE(view.value("playing", false)) << what << ": " << view.dump();
  EXPECT_TRUE(view.value("advanced", false)) << what << ": " << view.dump();
}

class CameraViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const auto reason = BrowserUnavailable()) GTEST_SKIP() << *reason;
  }
};

TEST_F(CameraViewTest, ConsoleAndDashboardPlayAndSurviveReloadAndCameraRestart) {
  const std::uint32_t domain = handpick::testing::TestDomain(0);
  std::string failure;
  auto camera = StartCamera(domain, "arm1", &failure);
  ASSERT_TRUE(camera) << failure;
  const int console_port = system_testing::FreePort();
  system_testing::ForgetConsoleUrl();
  auto station = system_testing::StartStation(
      domain, "arm1", {"--duration", "150", "--console-port", std::to_string(console_port)});
  const std::string console_url = system_testing::WaitForConsoleUrl(30s);
  ASSERT_FALSE(console_url.empty()) << "the station wrote no console URL";
  Dashboard dashboard = StartDashboard(domain, "arm1");
  ASSERT_FALSE(dashboard.url.empty()) << dashboard.process->output();

  auto browser = StartBrowserScript({"--console", console_url, "--dashboard", dashboard.url});
  const auto first = BrowserStep(*browser, "console", 90s, &failure);
  ASSERT_TRUE(first) << failure;
  std::cout << "console: " << first->dump() << std::endl;
  ExpectPlaying(*first, "the console's video");

  const auto two = BrowserStep(*browser, "two_viewers", 90s, &failure);
  ASSERT_TRUE(two) << failure;
  std::cout << "two viewers: " << two->dump() << std::endl;
  ExpectPlaying((*two)["dashboard"], "the dashboard's video");
  ExpectPlaying((*two)["console"], "the console's video beside the dashboard's");
  EXPECT_EQ((*two)["controls"], 0) << "the dashboard shows controls";
  EXPECT_EQ((*two)["accepted"], false)
      << "the dashboard's command was not refused: " << two->dump();
  EXPECT_NE((*two)["reply"].get<std::string>().find("read-only"), std::string::npos)
      << "the dashboard's command was not refused as read-only: " << two->dump();

  const auto reloaded = BrowserStep(*browser, "reload", 90s, &failure);
  ASSERT_TRUE(reloaded) << failure;
  std::cout << "reload: " << reloaded->dump() << std::endl;
  ExpectPlaying(*reloaded, "the console's video after a reload");

  ASSERT_TRUE(BrowserStep(*browser, "restart_camera", 30s, &failure)) << failure;
  camera->Signal(SIGKILL);  // no goodbye: the pages must notice the stream stopped
  camera->WaitForExit(10s);
  camera = StartCamera(domain, "arm1", &failure);
  ASSERT_TRUE(camera) << failure;
  // Watched while the pages join the new camera: its status counts both viewers.
  auto two_counted = std::async(std::launch::async, [domain] {
    return WaitForCameraStatus(
        domain, "arm1", [](const auto& s) { return s.viewers == 2; }, 90s);
  });
  browser->CloseStdin();
  const auto restarted = BrowserStep(*browser, "restarted", 120s, &failure);
  ASSERT_TRUE(restarted) << failure;
  std::cout << "camera restarted: " << restarted->dump() << std::endl;
  ExpectPlaying((*restarted)["console"], "the console's video after a camera restart");
  ExpectPlaying((*restarted)["dashboard"], "the dashboard's video after a camera restart");
  EXPECT_TRUE(two_counted.get()) << "the camera's status never counted the two viewers";

  const auto done = BrowserStep(*browser, "done", 60s, &failure);
  ASSERT_TRUE(done) << failure;
  EXPECT_TRUE((*done)["ok"]) << done->dump(2);
}

}  // namespace
}  // namespace handpick::camera_testing
