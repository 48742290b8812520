// handpick-virtual-bus: an emulated Dynamixel servo chain on a pseudo-terminal, for running
// the real serial driver and handpick-dxl without hardware.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "robot_server/tools/virtual_bus/virtual_bus_server.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"

namespace dxl = handpick::hardware::dynamixel;

int main(int argc, char** argv) {
  CLI::App app{
      "Emulates a chain of Dynamixel servos (Protocol 1.0 and 2.0) on a pseudo-terminal.\n"
      "Prints the pty path on stdout, links --link to it, and serves until SIGINT/SIGTERM.\n"
      "Fault commands over --control (one per line, e.g. with `socat - UNIX-CONNECT:PATH`):\n"
      "  fault ID overload|overheat on|off   silent ID on|off   wrongid ID on|off\n"
      "  delay ID 5ms   corrupt 0.01   jump ID TICKS   reversed ID on|off   clear   status\n"
      "  plug N on|off (the N-th servo of --servos, 1-based, on or off the line)\n"
      "  move ID TICKS (turn a servo by hand to a raw position; refused while its torque is on)",
      "handpick-virtual-bus"};
  handpick::app::CommonFlags common;
  handpick::app::AddCommonFlags(app, common);
  dxl::VirtualBusOptions options;
  std::string spec = "1:mx28-p1,2:mx28-p1,3:mx28-p1,4:ax12a";
  bool no_pacing = false;
  app.add_option("--link", options.link_path,
                 "Symlink to create for the pty slave (required, except with --print-config)");
  app.add_option("--servos", spec,
                 "Chain as ID:MODEL[:RATE][:unplugged],... (models mx28-p1, mx28-p2, ax12a; "
                 "RATE the servo's own baud rate, default --baud)")
      ->capture_default_str();
  app.add_option("--baud", options.baud, "Emulated line rate, bit/s")->capture_default_str();
  app.add_option("--control", options.control_path, "Unix socket for fault commands");
  app.add_flag("--no-wire-pacing", no_pacing, "Reply without emulating the frames' wire time");
  app.add_flag("--echo", options.echo, "Echo received bytes like a half-duplex adapter");
  app.add_flag("--arm-gravity", options.arm_gravity,
               "The first four servos carry the arm of the robot configuration (--config, or "
               "the defaults; --print-config shows it): waist, shoulder, elbow, wrist pitch, "
               "and report its gravity load");
  app.add_flag("--emulate-baud", options.emulate_baud,
               "A servo answers only when the host's line rate matches its baud_rate item");
  return handpick::app::RunProgram(app, argc, argv, common, [&] {
    options.robot_config = common.config_path();
    if (common.print_config) {
      return handpick::app::PrintConfig(handpick::config::LoadRobotConfig(options.robot_config));
    }
    if (options.link_path.empty()) {
      throw std::invalid_argument("--link PATH is required: where to link the pty for the driver");
    }
    options.servos = dxl::ParseServoSpec(spec);
    options.pace_wire_time = !no_pacing;
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // before the server's thread starts
    dxl::VirtualBusServer server(options);
    server.Start();
    std::cout << server.slave_path() << std::endl;
    int signal_number = 0;
    sigwait(&signals, &signal_number);
    server.Stop();
    return static_cast<int>(handpick::app::kExitOk);
  });
}
