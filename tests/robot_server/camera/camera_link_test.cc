// The camera's WebRTC video across the two-host link of tests/network (handpick-camera in the
// robot's namespace; the dashboard and headless Chromium in the operator's): congestion
// control lowers the shared encoder's bitrate under 20 % loss and raises it again once the
// loss ends; after a 5 s cut of the lossy link the video comes back by itself and the page said
// the camera was lost meanwhile. Bounds are generous safety limits for a loaded 2-core CI; the
// measured times are printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "shared/dds/wall_clock.h"
#include "tests/robot_server/camera/two_host_video.h"
#include "tests/support/system_launch.h"

namespace handpick::camera_testing {
namespace {

using namespace std::chrono_literals;
using network_testing::DelaySpec;
using nlohmann::json;

constexpr double kLoss = 0.20;
constexpr DelaySpec kDelay{.mean_ms = 30, .jitter_ms = 10, .seed = 15};
constexpr std::uint16_t kDelayQueue = 9;  // NFQUEUE numbers are per namespace
// A narrow range, so the climb back takes seconds: 300 -> 700 kbit/s at 8 %/s is 11 s.
constexpr const char* kCameraConfig = "bitrate_kbps: 900\nmin_bitrate_kbps: 300\n";

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool Streaming(const json& s) { return s["state"] == "CAMERA_STREAMING"; }

class CameraLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string problem = network_testing::NamespaceSupportProblem(); !problem.empty())
      GTEST_SKIP() << "two-host video tests skipped: " << problem;
    if (const auto reason = BrowserUnavailable())
      GTEST_SKIP() << "two-host video tests skipped: " << *reason;
  }

  // The two hosts, the dashboard and the watching page, playing.
  void StartWatching(int test_case, const std::string& robot_id, int every_ms) {
    rig_ = std::make_unique<TwoHostVideo>(test_case, robot_id);
    rig_->StartCamera(kCameraConfig);
    dashboard_ = rig_->StartDashboard();
    ASSERT_FALSE(dashboard_.url.empty()) << "the dashboard printed no URL";
    browser_ =
        rig_->StartBrowser({"--dashboard", dashboard_.url, "--watch", std::to_string(every_ms)});
    std::string failure;
    const auto playing = BrowserStep(*browser_, "playing", 90s, &failure);
    ASSERT_TRUE(playing) << failure;
    ASSERT_TRUE((*playing)["advanced"].get<bool>()) << playing->dump();
  }

  // The next "watch" line of the page (nullopt when it went quiet for 20 s); with `fresh`,
  // the first one written in the last second (older lines waiting in the pipe are skipped).
  std::optional<json> NextWatch(bool fresh = false) {
    const double since_ms = static_cast<double>(dds::WallClockMicros()) / 1000 - 1000;
    std::string failure;
    std::optional<json> line;
    do line = BrowserStep(*browser_, "watch", 20s, &failure);
    while (fresh && line && (*line)["t_ms"].get<double>() < since_ms);
    if (!line) ADD_FAILURE() << failure;
    return line;
  }

  // The newest camera status whose bitrate passes `test`, within `timeout`.
  std::optional<json> WaitBitrate(std::size_t from, const std::function<bool(double)>& test,
                                  std::chrono::seconds timeout) {
    return rig_->camera_status().WaitFor(
        [&](const json& s) { return Streaming(s) && test(s.value("bitrate_kbps", 0.0)); }, timeout,
        from);
  }

  void TearDown() override {
    if (browser_) browser_->CloseStdin();
    if (browser_) browser_->WaitForExit(20s);
  }

  std::unique_ptr<TwoHostVideo> rig_;
  Dashboard dashboard_;
  std::unique_ptr<handpick::testing::ChildProcess> browser_;
};

TEST_F(CameraLinkTest, UnderTwentyPercentLossTheEncoderBacksOffAndComesBackAfter) {
  ASSERT_NO_FATAL_FAILURE(StartWatching(0, "video-cc", 500));
  // The scrolling test pattern fills the configured 900 kbit/s on a clean link.
  ASSERT_TRUE(WaitBitrate(
      0, [](double kbps) { return kbps > 700; }, 20s))
      << "the encoder never reached 700 kbit/s on the clean link";

  rig_->link().AddRandomLoss(kLoss);
  auto delay = rig_->link().AddDelay(kDelayQueue, kDelay, 300);
  const auto lossy_since = std::chrono::steady_clock::now();
  const auto backed_off = WaitBitrate(
      rig_->camera_status().size(), [](double kbps) { return kbps < 450; }, 90s);
  ASSERT_TRUE(backed_off) << "the encoder stayed above 450 kbit/s for 90 s of 20 % loss";
  const double back_off_s = SecondsSince(lossy_since);

  rig_->link().RemoveRandomLoss(kLoss);
  const auto clean_since = std::chrono::steady_clock::now();
  const auto recovered = WaitBitrate(
      rig_->camera_status().size(), [](double kbps) { return kbps > 700; }, 90s);
  ASSERT_TRUE(recovered) << "the encoder stayed below 700 kbit/s for 90 s after the loss ended";
  const double recover_s = SecondsSince(clean_since);

  // The page still plays.
  const auto before = NextWatch(/*fresh=*/true);
  std::this_thread::sleep_for(1500ms);
  const auto after = NextWatch(/*fresh=*/true);
  ASSERT_TRUE(before && after);
  EXPECT_GT((*after)["newest_counter"].get<double>(), (*before)["newest_counter"].get<double>())
      << after->dump();
  std::printf(
      "congestion control (300..900 kbit/s): 20 %% loss + 30±10 ms -> the encoder below "
      "450 kbit/s after %.1f s (%.0f kbit/s); loss lifted -> above 700 kbit/s after %.1f s "
      "(%.0f kbit/s)\n",
      back_off_s, (*backed_off)["bitrate_kbps"].get<double>(), recover_s,
      (*recovered)["bitrate_kbps"].get<double>());
}

TEST_F(CameraLinkTest, AfterAFiveSecondCutOfTheLossyLinkTheVideoComesBackByItself) {
  ASSERT_NO_FATAL_FAILURE(StartWatching(1, "video-cut", 250));
  rig_->link().AddRandomLoss(kLoss);
  auto delay = rig_->link().AddDelay(kDelayQueue, kDelay, 300);
  std::this_thread::sleep_for(3s);
  const auto before_cut = NextWatch(/*fresh=*/true);
  ASSERT_TRUE(before_cut);

  rig_->link().Cut();
  const auto cut_at = std::chrono::steady_clock::now();
  bool said_lost = false;
  std::string overlay_during_cut;
  while (SecondsSince(cut_at) < 5.0) {
    const auto tick = NextWatch();
    ASSERT_TRUE(tick);
    if ((*tick)["camera_state"] == "LOST") {
      said_lost = true;
      overlay_during_cut = (*tick)["overlay"].get<std::string>();
    }
  }
  rig_->link().Restore();
  const auto restored_at = std::chrono::steady_clock::now();

  // Back: the counter advances past where it stood at the end of the cut, twice in a row.
  double newest = -1;
  int advancing = 0;
  std::optional<json> tick;
  while (advancing < 2 && SecondsSince(restored_at) < 60.0) {
    tick = NextWatch();
    ASSERT_TRUE(tick);
    const double counter =
        (*tick)["newest_counter"].is_number() ? (*tick)["newest_counter"].get<double>() : -1;
    advancing = counter > newest && newest >= 0 ? advancing + 1 : 0;
    newest = std::max(newest, counter);
  }
  const double back_s = SecondsSince(restored_at);
  ASSERT_EQ(advancing, 2) << "no video within 60 s of the link coming back: " << tick->dump();
  EXPECT_TRUE(said_lost) << "the page never said the camera was lost during the 5 s cut";
  EXPECT_NE(overlay_during_cut.find("link dropped"), std::string::npos) << overlay_during_cut;
  // The page's camera state is the camera's own again.
  std::optional<json> streaming;
  for (int i = 0; i < 40 && !streaming; ++i) {
    auto next = NextWatch();
    ASSERT_TRUE(next);
    if ((*next)["camera_state"] == "STREAMING") streaming = next;
  }
  EXPECT_TRUE(streaming) << "the page's camera state did not return to STREAMING";
  // The page's branches from before and during the cut are gone: one page, one viewer.
  const std::size_t now_index = rig_->camera_status().size();
  EXPECT_TRUE(rig_->camera_status().WaitFor(
      [](const json& s) { return Streaming(s) && s["viewers"] == 1; }, 20s, now_index))
      << "the camera still serves the page's earlier branches";
  std::printf(
      "5 s cut of the lossy link (20 %% loss + 30±10 ms): the page said '%s'; frames again %.1f s "
      "after the link came back (page joins: %d)\n",
      overlay_during_cut.c_str(), back_s, tick->value("joins", 0));
}

}  // namespace
}  // namespace handpick::camera_testing
