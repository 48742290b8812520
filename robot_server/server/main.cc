// robot_server: the program on the arm's computer. Subscribes to the operator's targets,
// gestures and commands over DDS, runs the controller and drives the servos.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>

#include "robot_server/hardware/dynamixel/serial_device_check.h"
#include "robot_server/hardware/hardware_config_validation.h"
#include "robot_server/server/robot_node.h"
#include "shared/app/program.h"
#include "shared/app/state_directory.h"
#include "shared/app/thread_priority.h"
#include "shared/config/config_loader.h"
#include "shared/dds/dds_flags.h"

namespace {

std::atomic<bool> g_stop{false};

void OnSignal(int) { g_stop.store(true); }

// "sim" or "dynamixel:DEVICE" from --hardware, applied over the configuration.
void ApplyHardwareFlag(const std::string& hardware, handpick::config::RobotConfig* config) {
  if (hardware.empty()) return;
  auto* bus = config->mutable_servo_bus();
  if (hardware == "sim") {
    bus->set_backend("sim");
  } else if (hardware.rfind("dynamixel:", 0) == 0 && hardware.size() > 10) {
    bus->set_backend("dynamixel");
    bus->set_device(hardware.substr(10));
  } else {
    throw std::invalid_argument("--hardware '" + hardware +
                                "' is not understood; use sim or dynamixel:/dev/ttyUSB0");
  }
}

// A missing or forbidden serial device is one message, before any bring-up attempt.
void RequireServoDevice(const handpick::config::ServoBusConfig& bus) {
  if (bus.backend() != "dynamixel") return;
  if (const auto problem = handpick::hardware::dynamixel::SerialDeviceProblem(bus.device())) {
    throw std::runtime_error(*problem);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App app{"handpick robot_server: drives the arm from the operator's hand over DDS",
               "robot_server"};
  app::CommonFlags common;
  dds::DdsFlags dds_flags;
  std::string hardware;
  double duration_s = 0;
  std::string state_dir = app::DefaultStateDirectory().string();
  harvest_log::Retention retention;
  bool no_harvest_log = false;
  int realtime_priority = 0;
  app::AddCommonFlags(app, common);
  dds::AddDdsFlags(app, dds_flags);
  app::AddRealtimePriorityFlag(app, realtime_priority);
  app.add_option("--hardware", hardware,
                 "Servo bus: sim (simulated arm) or dynamixel:DEVICE (e.g. dynamixel:/dev/ttyUSB0, "
                 "or a handpick-virtual-bus link); default from the config (sim)");
  app.add_option("--duration", duration_s,
                 "Stop after this many seconds (0 = until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--state-dir", state_dir,
                 "Directory of the crash-safe pick journal (pick-journal-ROBOT_ID.txt), read at "
                 "start to report a pick the last run left unfinished, and of the harvest log "
                 "(harvest-log-ROBOT_ID.sqlite: every pick, session and fault)")
      ->capture_default_str();
  app.add_option("--harvest-log-days", retention.days,
                 "Days the harvest log keeps; older picks, sessions and faults are deleted")
      ->check(CLI::Range(1.0, 36500.0))
      ->capture_default_str();
  app.add_flag("--no-harvest-log", no_harvest_log,
               "Keep no harvest log (a read-only disk, or measuring what the log costs)");
  return app::RunProgram(app, argc, argv, common, [&]() {
    auto config = hardware::LoadCheckedRobotConfig(common.config_path());
    ApplyHardwareFlag(hardware, &config);
    if (app.count("--robot-id") > 0 || std::getenv("HANDPICK_ROBOT_ID") != nullptr) {
      config.set_robot_id(dds_flags.robot_id);
    }
    if (common.print_config) return app::PrintConfig(config);
    RequireServoDevice(config.servo_bus());
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    app::EnterRealtimeClass(realtime_priority, "robot");
    robot::RobotNode node({config, dds_flags, duration_s, state_dir, retention, !no_harvest_log});
    return node.Run(g_stop);
  });
}
