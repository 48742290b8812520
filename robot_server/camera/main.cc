// handpick-camera: the robot's camera as its own process. Streams the configured camera (a
// V4L2 device or a test pattern) as H.264, publishes the frames and the camera's health over
// DDS, and keeps retrying a missing or failed camera. Its own program and systemd unit, so a
// media fault can never stall the arm's control loop.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "robot_server/camera/camera_node.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"
#include "shared/dds/dds_flags.h"

namespace {

std::atomic<bool> g_stop{false};

void OnSignal(int) { g_stop.store(true); }

// The process's CPU time (user + system, all threads) in seconds.
double CpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// One JSON line on stdout: the share of one core the camera process used over its run.
void PrintCpuReport(double cpu_s, double wall_s, const handpick::config::CameraConfig& config) {
  std::printf(
      "{\"camera_cpu_percent_of_one_core\": %.1f, \"cpu_s\": %.2f, \"wall_s\": %.2f, "
      "\"width\": %d, \"height\": %d, \"frame_rate\": %d, \"bitrate_kbps\": %d}\n",
      100.0 * cpu_s / wall_s, cpu_s, wall_s, config.width(), config.height(), config.frame_rate(),
      config.bitrate_kbps());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App app{
      "handpick-camera: the robot's camera as H.264 over DDS, with its health "
      "(streaming, no device, stalled) on handpick_camera_status",
      "handpick-camera"};
  app::CommonFlags common;
  dds::DdsFlags dds_flags;
  camera::CameraNodeOptions options;
  std::string device;
  bool test_source = false;
  bool cpu_report = false;
  app::AddCommonFlags(app, common);
  dds::AddDdsFlags(app, dds_flags);
  app.add_flag("--test-source", test_source,
               "Stream the moving test pattern whatever the config says (demos, tests)");
  app.add_option("--device", device, "V4L2 device node, e.g. /dev/video0 (sets source V4L2)");
  app.add_option("--duration", options.run_seconds,
                 "Stop after this many seconds (0 = until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--simulate-stall-after", options.stall_after_s,
                 "Fault injection: the source stops delivering frames after this many seconds "
                 "while the process keeps running (0 = never)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--cpu-report", cpu_report,
               "At exit, print one JSON line: the CPU the process used as a share of one core "
               "(the camera's cost on the robot computer; run with --duration)");
  return app::RunProgram(app, argc, argv, common, [&]() {
    auto config = config::LoadCameraConfig(common.config_path());
    if (!device.empty()) {
      config.set_source(config::CAMERA_SOURCE_V4L2);
      config.set_device(device);
    }
    if (test_source) config.set_source(config::CAMERA_SOURCE_TEST);
    if (app.count("--robot-id") > 0 || std::getenv("HANDPICK_ROBOT_ID") != nullptr) {
      config.set_robot_id(dds_flags.robot_id);
    }
    if (common.print_config) return app::PrintConfig(config);
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    options.config = config;
    options.robot_id = config.robot_id();
    const dds::Participant participant = dds::MakeParticipant(dds_flags);
    camera::CameraNode node(participant, std::move(options));
    const double cpu_before = CpuSeconds();
    const auto wall_before = std::chrono::steady_clock::now();
    const int exit_code = node.Run(g_stop);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall_before;
    if (cpu_report) PrintCpuReport(CpuSeconds() - cpu_before, wall.count(), config);
    return exit_code;
  });
}
