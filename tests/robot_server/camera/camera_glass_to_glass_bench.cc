// Glass to glass on one machine: handpick-camera --test-source stamps each frame with its capture
// time, the dashboard's page in headless Chromium reads the stamp of every displayed frame
// (requestVideoFrameCallback's expected display time) and reports the latency percentiles,
// the frames dropped (counter gaps) and the received bitrate.
//   camera_glass_to_glass_bench [--seconds 20] [--json]
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "tests/robot_server/camera/camera_rig.h"
#include "tests/support/dds_test_env.h"

namespace {

using namespace std::chrono_literals;
using namespace handpick::camera_testing;

int Run(int seconds, bool json) {
  if (const auto reason = BrowserUnavailable()) {
    std::cerr << "camera_glass_to_glass_bench: cannot run: " << *reason << "\n";
    return 77;
  }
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
  if (json) {
    std::cout << result->dump() << std::endl;
  } else {
    const auto& latency = (*result)["latency_ms"];
    std::cout << "glass to glass (capture -> displayed), 640x480 at 30 frames/s, " << seconds
              << " s: p50 " << latency["p50"] << " ms, p99 " << latency["p99"] << " ms, max "
              << latency["max"] << " ms\n  frames " << (*result)["frames"] << " of "
              << (*result)["frames_expected"] << " (dropped " << (*result)["dropped_percent"]
              << " %), " << (*result)["fps"] << " frames/s, bitrate " << (*result)["bitrate_kbps"]
              << " kbit/s" << std::endl;
  }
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
  app.add_option("--seconds", seconds, "How long to measure")->check(CLI::Range(2, 3600));
  app.add_flag("--json", json, "One JSON line instead of text");
  CLI11_PARSE(app, argc, argv);
  setenv("HANDPICK_SOURCE_DIR", HANDPICK_SOURCE_DIR_DEFAULT, 0);  // run by hand, not by ctest
  return Run(seconds, json);
}
