// operator_station: the operator's program. Reads the hand (Leap, a recording or the scripted
// operator), maps it onto the arm's workspace and drives the robot over DDS.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>

#include "operator_station/station/station_node.h"
#include "shared/app/program.h"
#include "shared/app/thread_priority.h"
#include "shared/config/config_loader.h"
#include "shared/dds/dds_flags.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }

std::string HostName() {
  char name[64] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "station";
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App app{"handpick operator_station: drives the arm from the operator's hand over DDS",
               "operator_station"};
  app::CommonFlags common;
  dds::DdsFlags dds_flags;
  std::string source;
  std::string script;
  int fruits = 0;
  bool json = false;
  bool fast = false;
  station::StationOptions options;
  options.station_id = HostName();
  int realtime_priority = 0;
  app::AddCommonFlags(app, common);
  dds::AddDdsFlags(app, dds_flags);
  app::AddRealtimePriorityFlag(app, realtime_priority);
  app.add_option("--source", source,
                 "Hand source: scripted, leapc, the Leap tracking service's WebSocket "
                 "(ws://HOST[:PORT][/PATH], e.g. ws://127.0.0.1:6437/v6.json; reconnects when "
                 "the service restarts), or a recording file (.ndjson[.gz], or a handpick "
                 ".mcap); default from the config (scripted)");
  app.add_option("--fruits", fruits, "Scripted operator: number of fruits to pick")
      ->check(CLI::Range(1, 1000));
  app.add_flag("--fast", fast, "Replay recordings as fast as possible instead of in real time");
  app.add_option("--station-id", options.station_id, "Name of this station in commands")
      ->capture_default_str();
  app.add_option("--commands", script,
                 "Timed commands for unattended runs, e.g. \"2:ready,4:tracking-on,60:zero\"");
  app.add_flag("--auto-start", options.auto_start,
               "Wait for the robot, switch it to picking-ready and tracking, then start the hand");
  app.add_flag("--exit-when-done", options.exit_when_done,
               "Exit when the source has ended and the robot has finished its last pick");
  app.add_option("--duration", options.duration_s, "Stop after this many seconds (0 = no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--console-port", options.console_port,
                 "Browser console's TCP port (0 = off); when the default port is busy the "
                 "console is off with a warning")
      ->capture_default_str();
  app.add_option("--console-bind", options.console_bind,
                 "Address the console listens on (0.0.0.0 for phones and laptops on the LAN: "
                 "HTTPS, with the certificate of web_access in the configuration or a "
                 "self-signed one; the URL to open, with its token, is logged at start)")
      ->capture_default_str();
  app.add_flag("--json", json, "Print the session summary as one JSON line on stdout at the end");
  return app::RunProgram(app, argc, argv, common, [&]() {
    auto config = config::LoadOperatorConfig(common.config_path());
    auto* source_config = config.mutable_hand()->mutable_source();
    if (!source.empty()) source_config->set_source(source);
    if (fruits > 0) source_config->mutable_scripted()->set_fruit_count(fruits);
    if (fast) source_config->set_realtime(false);
    if (app.count("--robot-id") > 0 || std::getenv("HANDPICK_ROBOT_ID") != nullptr) {
      config.set_robot_id(dds_flags.robot_id);
    }
    if (common.print_config) return app::PrintConfig(config);
    options.config = config;
    options.dds = dds_flags;
    options.script = station::ParseCommandScript(script);
    options.console_port_explicit = app.count("--console-port") > 0;
    options.interactive = isatty(STDIN_FILENO) && isatty(STDERR_FILENO);
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    app::EnterRealtimeClass(realtime_priority, "station");
    station::StationNode node(std::move(options));
    const int code = node.Run(g_stop);
    const station::SessionSummary summary = node.Summary();
    std::cerr << summary.ToText() << "\n";
    if (json) std::cout << summary.ToJson() << std::endl;
    return code;
  });
}
