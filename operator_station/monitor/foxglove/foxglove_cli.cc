#include "operator_station/monitor/foxglove/foxglove_cli.h"

#include <CLI/CLI.hpp>

namespace handpick::foxglove_bridge {

CLI::App* AddFoxgloveCommand(CLI::App& app, FoxgloveOptions& options) {
  CLI::App* command = app.add_subcommand(
      "foxglove",
      "Serve the live telemetry of every robot to Foxglove (foxglove.websocket.v1): every "
      "handpick topic as a protobuf channel, /<robot>/tf link transforms, /<robot>/log faults "
      "and the /<robot>/robot_description URDF parameter for the 3D panel");
  command->add_option("--port", options.port, "TCP port to listen on (0 = any free port)")
      ->capture_default_str();
  command
      ->add_option("--bind", options.bind_address,
                   "Address to listen on (0.0.0.0 = every interface: then WSS only, with a "
                   "token in the printed URL)")
      ->capture_default_str();
  command->add_option("--allow-origin", options.access.extra_origins,
                      "A web page origin that may connect besides programs without one, e.g. "
                      "https://app.foxglove.dev (repeatable); other pages are refused");
  command
      ->add_option("--robot-config", options.robot_config,
                   "robot_server config file whose arm gives the link transforms and URDF "
                   "(default: the built-in arm)")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--robot-timeout", options.robot_timeout_s,
                   "Seconds without data after which a robot's channels are unadvertised")
      ->check(CLI::Range(0.5, 3600.0))
      ->capture_default_str();
  command
      ->add_option("--status-interval", options.status_interval_s,
                   "Seconds between status lines on stderr (clients, channels, msg/s)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  command->footer(
      "Prints the server's URL on stdout once listening. In Foxglove: Open connection -> "
      "Foxglove WebSocket -> that URL; 3D panel -> add a URDF layer from the parameter "
      "/<robot>/robot_description. A client that cannot keep up loses messages (up to 8 MiB "
      "queued per client); it never slows the others or DDS.");
  return command;
}

}  // namespace handpick::foxglove_bridge
