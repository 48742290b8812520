// Starting the camera's video path for browser tests and the bench: handpick-camera-webrtc
// (the stamped test picture over WebRTC), handpick-monitor dashboard and tests/js/camera_view.mjs
// in headless Chromium, as real processes on a test DDS domain.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tests/system/system_launch.h"

namespace handpick::camera_testing {

using handpick::testing::ChildProcess;

// Why the browser checks cannot run here (no Chromium, node or playwright-core), or nullopt.
std::optional<std::string> BrowserUnavailable();

// handpick-camera-webrtc for `robot_id` on `domain`, once it says it streams; nullptr (with
// its output in `failure`) when it does not within 20 s.
std::unique_ptr<ChildProcess> StartCamera(std::uint32_t domain, const std::string& robot_id,
                                          std::string* failure);

// A read-only dashboard on a free port and the URL it printed ("" when it printed none).
struct Dashboard {
  std::unique_ptr<ChildProcess> process;
  std::string url;
};
Dashboard StartDashboard(std::uint32_t domain, const std::string& robot_id);

// node tests/js/camera_view.mjs with `args`.
std::unique_ptr<ChildProcess> StartBrowserScript(const std::vector<std::string>& args);

// The next JSON line of the browser script whose "step" is `step` (nullopt when the script
// ended or went quiet for `timeout`; `failure` says which).
std::optional<nlohmann::json> BrowserStep(ChildProcess& browser, const std::string& step,
                                          std::chrono::seconds timeout, std::string* failure);

}  // namespace handpick::camera_testing
