// Starting the camera's video path for browser tests and the bench: handpick-camera
// --test-source (the stamped test pattern, served over WebRTC), handpick-monitor dashboard and
// tests/js/camera_view.mjs in headless Chromium, as real processes on a test DDS domain.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "handpick_robot.h"
#include "tests/support/system_launch.h"

namespace handpick::camera_testing {

using handpick::testing::ChildProcess;

// The built handpick-camera.
std::string CameraProgram();

// Why the browser checks cannot run here (no Chromium, node or playwright-core), or nullopt.
std::optional<std::string> BrowserUnavailable();

// handpick-camera --test-source for `robot_id` on `domain`, once its status says it streams;
// nullptr (with its output in `failure`) when it does not within 20 s.
std::unique_ptr<ChildProcess> StartCamera(std::uint32_t domain, const std::string& robot_id,
                                          std::string* failure);

// The first status of `robot_id`'s camera on `domain` that `wanted` accepts within `timeout`;
// nullopt when none did, or when `camera` (if given) exited first.
std::optional<handpick_CameraStatus> WaitForCameraStatus(
    std::uint32_t domain, const std::string& robot_id,
    const std::function<bool(const handpick_CameraStatus&)>& wanted,
    std::chrono::milliseconds timeout, ChildProcess* camera = nullptr);

// A read-only dashboard on a free port and the URL it printed ("" when it printed none).
struct Dashboard {
  std::unique_ptr<ChildProcess> process;
  std::string url;
};
Dashboard StartDashboard(std::uint32_t domain, const std::string& robot_id);
// `process` (a dashboard just started) with the URL it prints first ("" when none in 30 s).
Dashboard WithPrintedUrl(std::unique_ptr<ChildProcess> process);

// node tests/js/camera_view.mjs with `args`.
std::unique_ptr<ChildProcess> StartBrowserScript(const std::vector<std::string>& args);
// The same as a command line: {node, script, args...} (to start it elsewhere, e.g. in a
// network namespace).
std::vector<std::string> BrowserScriptCommand(const std::vector<std::string>& args);

// The next JSON line of the browser script whose "step" is `step` (nullopt when the script
// ended or went quiet for `timeout`; `failure` says which).
std::optional<nlohmann::json> BrowserStep(ChildProcess& browser, const std::string& step,
                                          std::chrono::seconds timeout, std::string* failure);

}  // namespace handpick::camera_testing
