#include "tests/robot_server/camera/camera_rig.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "handpick_robot.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/dds/text_field.h"
#include "tests/support/built_program.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/js_checks.h"

namespace handpick::camera_testing {
namespace {

using namespace std::chrono_literals;

constexpr const char* kChromium = "/usr/bin/chromium";
constexpr const char* kNode = "/usr/bin/node";

}  // namespace

std::string CameraProgram() { return handpick::testing::BuiltProgram(HANDPICK_CAMERA_PROGRAM); }

std::optional<std::string> BrowserUnavailable() {
  if (access(kChromium, X_OK) != 0 || access(kNode, X_OK) != 0)
    return std::string("needs ") + kChromium + " and " + kNode +
           " (apt-get install chromium nodejs)";
  return handpick::testing::JsChecksUnavailable("playwright-core");
}

std::unique_ptr<ChildProcess> StartCamera(std::uint32_t domain, const std::string& robot_id,
                                          std::string* failure) {
  auto camera = std::make_unique<ChildProcess>(
      CameraProgram(),
      system_testing::WithDds({"--test-source", "--robot-id", robot_id, "--log-level", "warn"},
                              domain));
  const auto streaming = WaitForCameraStatus(
      domain, robot_id, [](const auto& s) { return s.state == handpick_CAMERA_STREAMING; }, 20s,
      camera.get());
  if (streaming) return camera;
  *failure = "handpick-camera --test-source did not start streaming: " + camera->output();
  return nullptr;
}

std::optional<handpick_CameraStatus> WaitForCameraStatus(
    std::uint32_t domain, const std::string& robot_id,
    const std::function<bool(const handpick_CameraStatus&)>& wanted,
    std::chrono::milliseconds timeout, ChildProcess* camera) {
  const dds::Participant participant =
      dds::MakeParticipant(handpick::testing::LoopbackFlags(domain));
  dds::Reader<handpick_CameraStatus> statuses(participant);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline && !(camera && camera->WaitForExit(0ms))) {
    if (auto taken = statuses.Take(); taken.ok()) {
      for (const auto& status : taken->samples) {
        if (dds::TextOf(status.robot_id) == robot_id && wanted(status)) return status;
      }
    }
    std::this_thread::sleep_for(20ms);
  }
  return std::nullopt;
}

Dashboard StartDashboard(std::uint32_t domain, const std::string& robot_id) {
  return WithPrintedUrl(
      system_testing::StartMonitor(domain, {"dashboard", "--port", "0", "--robot-id", robot_id}));
}

Dashboard WithPrintedUrl(std::unique_ptr<ChildProcess> process) {
  Dashboard dashboard;
  dashboard.process = std::move(process);
  const std::string prefix = "dashboard: ";
  for (int i = 0; i < 20 && dashboard.url.empty(); ++i) {
    const auto line = dashboard.process->ReadLine(30s);
    if (!line) break;
    if (line->rfind(prefix, 0) == 0) dashboard.url = line->substr(prefix.size());
  }
  return dashboard;
}

std::vector<std::string> BrowserScriptCommand(const std::vector<std::string>& args) {
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  std::vector<std::string> command = {
      kNode, (std::filesystem::path(source ? source : ".") / "tests/js/camera_view.mjs").string()};
  command.insert(command.end(), args.begin(), args.end());
  return command;
}

std::unique_ptr<ChildProcess> StartBrowserScript(const std::vector<std::string>& args) {
  std::vector<std::string> command = BrowserScriptCommand(args);
  return std::make_unique<ChildProcess>(
      command[0], std::vector<std::string>(command.begin() + 1, command.end()));
}

std::optional<nlohmann::json> BrowserStep(ChildProcess& browser, const std::string& step,
                                          std::chrono::seconds timeout, std::string* failure) {
  while (const auto line = system_testing::ReadJsonLine(browser, timeout)) {
    if ((*line)["step"] == step) return line;
    if ((*line)["step"] == "done") {
      *failure = "the browser script ended before '" + step + "': " + line->dump();
      return std::nullopt;
    }
  }
  *failure = "no '" + step + "' from the browser script: " + browser.output();
  return std::nullopt;
}

}  // namespace handpick::camera_testing
