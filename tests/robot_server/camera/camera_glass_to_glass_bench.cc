// Glass to glass: handpick-camera --test-source stamps each frame with its capture time, the
// dashboard's page in headless Chromium reads the stamp of every displayed frame
// (requestVideoFrameCallback's expected display time) and reports the latency percentiles,
// the frames dropped (counter gaps) and the received bitrate.
//   camera_glass_to_glass_bench [--seconds 20] [--json]            one machine
//   camera_glass_to_glass_bench --lossy [--seconds 20] [--json]    two hosts (network
//     namespaces, tests/network), the link losing 20 % of the packets each way with 30 ± 10 ms
//     delay; also prints the camera's own encoded bitrate (congestion control) meanwhile
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "shared/dds/wall_clock.h"
#include "tests/robot_server/camera/camera_rig.h"
#include "tests/robot_server/camera/two_host_video.h"
#include "tests/support/dds_test_env.h"

namespace {

using namespace std::chrono_literals;
using namespace handpick::camera_testing;

constexpr double kLoss = 0.20;
constexpr handpick::network_testing::DelaySpec kDelay{.mean_ms = 30, .jitter_ms = 10, .seed = 3};

void Print(const nlohmann::json& result, int seconds, const std::string& link, bool json) {
  if (json) {
    std::cout << result.dump() << std::endl;
    return;
  }
  const auto& latency = result["latency_ms"];
  std::cout << "glass to glass (capture -> displayed), 640x480 at 30 frames/s, " << seconds
            << " s, " << link << ": p50 " << latency["p50"] << " ms, p99 " << latency["p99"]
            << " ms, max " << latency["max"] << " ms\n  frames " << result["frames"] << " of "
            << result["frames_expected"] << " (dropped " << result["dropped_percent"] << " %), "
            << result["fps"] << " frames/s, bitrate " << result["bitrate_kbps"]
            << " kbit/s received";
  if (result.contains("encoder_kbps")) {
    std::cout << ", " << result["encoder_kbps"] << " kbit/s encoded (camera status mean)";
  }
  std::cout << "\n  receiver (Chromium): " << result["receiver"].dump() << std::endl;
}

int OneMachine(int seconds, bool json) {
  const std::uint32_t domain = handpick::testing::TestDomain(0);
  std::string failure;
  auto camera = StartCamera(domain, "arm1", &failure);
  if (!camera) {
    std::cerr << "camera_glass_to_glass_bench: " << failure << "\n";
    return 1;
  }
  Dashboard dashboard = StartDashboard(domain, "arm1");
  if (dashboard.url.empty()) {
    std::cerr << "camera_glass_to_glass_bench: the dashboard printed no URL\n";
    return 1;
  }
  auto browser =
      StartBrowserScript({"--dashboard", dashboard.url, "--bench", std::to_string(seconds)});
  const auto result = BrowserStep(*browser, "bench", std::chrono::seconds(seconds + 90), &failure);
  if (!result) {
    std::cerr << "camera_glass_to_glass_bench: " << failure << "\n";
    return 1;
  }
  Print(*result, seconds, "one machine", json);
  return 0;
}

int Lossy(int seconds, bool json) {
  if (const std::string problem = handpick::network_testing::NamespaceSupportProblem();
      !problem.empty()) {
    std::cerr << "camera_glass_to_glass_bench --lossy: cannot run: " << problem << "\n";
    return 77;
  }
  TwoHostVideo rig(0, "arm1");
  rig.StartCamera("");
  Dashboard dashboard = rig.StartDashboard();
  if (dashboard.url.empty()) {
    std::cerr << "camera_glass_to_glass_bench: the dashboard printed no URL\n";
    return 1;
  }
  rig.link().AddRandomLoss(kLoss);
  auto delay = rig.link().AddDelay(7, kDelay, seconds + 200);
  const std::int64_t from_us = handpick::dds::WallClockMicros();
  auto browser =
      rig.StartBrowser({"--dashboard", dashboard.url, "--bench", std::to_string(seconds)});
  std::string failure;
  auto result = BrowserStep(*browser, "bench", std::chrono::seconds(seconds + 150), &failure);
  if (!result) {
    std::cerr << "camera_glass_to_glass_bench: " << failure << "\n";
    return 1;
  }
  // The encoder's own rate over the measured seconds (the page measures the last `seconds`).
  const std::int64_t to_us = handpick::dds::WallClockMicros();
  (*result)["encoder_kbps"] = MeanStatusField(rig.camera_status().Samples(), "bitrate_kbps",
                                              to_us - std::int64_t{seconds} * 1'000'000, to_us);
  (*result)["link"] = "20 % loss + 30 ± 10 ms each way";
  (*result)["link_since_s"] = static_cast<double>(to_us - from_us) / 1e6;
  Print(*result, seconds, "two hosts, 20 % loss + 30 ± 10 ms each way", json);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Glass-to-glass latency, dropped frames and bitrate of the camera's WebRTC video "
      "in headless Chromium (handpick-camera --test-source -> dashboard page)",
      "camera_glass_to_glass_bench"};
  int seconds = 20;
  bool json = false;
  bool lossy = false;
  app.add_option("--seconds", seconds, "How long to measure")->check(CLI::Range(2, 3600));
  app.add_flag("--json", json, "One JSON line instead of text");
  app.add_flag("--lossy", lossy,
               "Across two network namespaces with 20 % loss and 30 ± 10 ms delay each way "
               "(needs root)");
  CLI11_PARSE(app, argc, argv);
  setenv("HANDPICK_SOURCE_DIR", HANDPICK_SOURCE_DIR_DEFAULT, 0);  // run by hand, not by ctest
  if (const auto reason = BrowserUnavailable()) {
    std::cerr << "camera_glass_to_glass_bench: cannot run: " << *reason << "\n";
    return 77;
  }
  try {
    return lossy ? Lossy(seconds, json) : OneMachine(seconds, json);
  } catch (const std::exception& e) {
    std::cerr << "camera_glass_to_glass_bench: " << e.what() << "\n";
    return 1;
  }
}
