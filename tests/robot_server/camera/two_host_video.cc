#include "tests/robot_server/camera/two_host_video.h"

#include <signal.h>

#include <stdexcept>

#include "tests/network/namespace_launch.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::camera_testing {

using namespace std::chrono_literals;
using nlohmann::json;

TwoHostVideo::TwoHostVideo(int test_case, const std::string& robot_id) : robot_id_(robot_id) {
  network_testing::NamespacePair::RemoveStale();
  net_ = std::make_unique<network_testing::NamespacePair>(test_case);
  link_ =
      std::make_unique<network_testing::LinkImpairment>(net_->robot_ns(), net_->robot_interface());
  domain_ = handpick::testing::TestDomain(test_case);
}

void TwoHostVideo::StartCamera(const std::string& camera_config) {
  const auto config = system_testing::WriteTestFile(robot_id_ + "-camera.pbtxt", camera_config);
  std::vector<std::string> args = {"--test-source", "--config",    config.string(), "--robot-id",
                                   robot_id_,       "--log-level", "info"};
  const std::vector<std::string> dds = DdsArgs(true);
  args.insert(args.end(), dds.begin(), dds.end());
  camera_ = network_testing::StartInNamespace(net_->robot_ns(), CameraProgram(), args);
  status_ = std::make_unique<network_testing::MonitorFeed>(net_->robot_ns(), "camera_status",
                                                           robot_id_, DdsArgs(true));
  if (!status_->WaitFor([](const json& s) { return s["state"] == "CAMERA_STREAMING"; }, 30s)) {
    throw std::runtime_error("handpick-camera did not report STREAMING within 30 s: " +
                             camera_->output());
  }
}

TwoHostVideo::~TwoHostVideo() {
  status_.reset();
  if (camera_) system_testing::Stop(*camera_, 10s);
}

// The Wi-Fi unicast DDS profile, each host naming the other as its peer; a process beside the
// camera names its own host (the monitors of tests/network do the same).
std::vector<std::string> TwoHostVideo::DdsArgs(bool on_robot_host) const {
  return network_testing::WifiDdsArgs(
      domain_, on_robot_host ? net_->operator_address() : net_->robot_address());
}

Dashboard TwoHostVideo::StartDashboard(const std::vector<std::string>& monitor_flags) {
  std::vector<std::string> args = monitor_flags;
  for (const char* arg : {"dashboard", "--port", "0", "--robot-id"}) args.emplace_back(arg);
  args.push_back(robot_id_);
  const std::vector<std::string> dds = DdsArgs(false);
  args.insert(args.end(), dds.begin(), dds.end());
  return WithPrintedUrl(network_testing::StartInNamespace(net_->operator_ns(),
                                                          system_testing::MonitorProgram(), args));
}

std::unique_ptr<ChildProcess> TwoHostVideo::StartBrowser(const std::vector<std::string>& args) {
  std::vector<std::string> command = BrowserScriptCommand(args);
  return StartOnOperatorHost(command[0],
                             std::vector<std::string>(command.begin() + 1, command.end()));
}

std::unique_ptr<ChildProcess> TwoHostVideo::StartOnOperatorHost(
    const std::string& program, const std::vector<std::string>& args) {
  return network_testing::StartInNamespace(net_->operator_ns(), program, args);
}

double MeanStatusField(const std::vector<json>& statuses, const std::string& field,
                       std::int64_t from_us, std::int64_t to_us) {
  double sum = 0;
  int count = 0;
  for (const json& status : statuses) {
    const std::int64_t time_us = status.value("time_us", std::int64_t{0});
    if (time_us < from_us || time_us >= to_us || status["state"] != "CAMERA_STREAMING") continue;
    sum += status.value(field, 0.0);
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace handpick::camera_testing
