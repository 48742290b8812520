#include "operator_station/monitor/monitor_cli.h"

#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>

#include "operator_station/console/console_access.h"
#include "operator_station/monitor/dashboard/dashboard_command.h"
#include "operator_station/monitor/echo_command.h"
#include "operator_station/monitor/foxglove/foxglove_cli.h"
#include "operator_station/monitor/harvest_log_command.h"
#include "operator_station/monitor/monitor_qos.h"
#include "operator_station/monitor/recording/recording_cli.h"
#include "operator_station/monitor/report/harvest_report_command.h"
#include "operator_station/monitor/stats_command.h"
#include "operator_station/monitor/status_command.h"
#include "operator_station/monitor/stop_signal.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"
#include "shared/dds/dds_flags.h"
#include "shared/wire/topic_catalog.h"

namespace handpick::monitor {
namespace {

constexpr const char* kCommonFooter =
    "Every option goes before or after the subcommand. Logs go to stderr, data to stdout.";

// A monitor is a passive observer: where it shares a machine with the control path (the
// station's laptop, a test host) it must not take CPU time from it. Twenty monitors woken by
// every sample at nice 0 delayed the station's and robot's own threads (hand -> goal p99 x4.7).
constexpr int kDefaultMonitorNice = 10;

struct MonitorFlags {
  int nice = kDefaultMonitorNice;
  app::CommonFlags common;
  dds::DdsFlags dds;
  StatusOptions status;
  EchoOptions echo;
  std::string echo_topic;
  StatsOptions stats;
  recording::RecordingFlags recording;
  foxglove_bridge::FoxgloveOptions foxglove;
  dashboard::DashboardOptions dashboard;
  HarvestLogFlags harvest_log;
  report::ReportFlags report;
};

// The DDS flags on a subcommand, with --robot-id as a filter (default: every robot).
void AddMonitorDdsFlags(CLI::App& command, dds::DdsFlags& flags) {
  dds::AddDdsFlags(command, flags);
  command.get_option("--robot-id")
      ->description("only this robot (also from HANDPICK_ROBOT_ID); default: every robot")
      ->default_str("");
}

std::string ValidateTopic(const std::string& name) {
  if (wire::ParseTopicName(name)) return {};
  return "unknown topic '" + name + "'; topics: " + wire::TopicNameList() +
         " (or their DDS names handpick_<topic>)";
}

CLI::App* AddStatusCommand(CLI::App& app, MonitorFlags& flags) {
  CLI::App* status = app.add_subcommand(
      "status",
      "Live view of every robot on the domain: mode, harvest phase, tracking, link, "
      "latches, fruit count, last pick, speed, last fault, each joint's servo temperature "
      "and load, age of the status");
  status->add_flag("--once", flags.status.once,
                   "Print the current status of each robot and exit (1 when none answers)");
  status
      ->add_option("--timeout", flags.status.timeout_s,
                   "With --once: seconds to wait for the statuses")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  status->add_flag("--json", flags.status.json,
                   "One JSON object per robot and line: the status's fields, age_s and joints "
                   "(name, temperature_c, load_fraction, stale)");
  AddMonitorDdsFlags(*status, flags.dds);
  status->footer(std::string("On a terminal the table is redrawn ~5 times a second; otherwise "
                             "(and with --json) one line is printed per change of the status or "
                             "of a temperature. TEMP_C and LOAD_% list the joints waist/"
                             "shoulder/elbow/wrist_pitch (? = stale reading). ") +
                 kCommonFooter);
  return status;
}

CLI::App* AddEchoCommand(CLI::App& app, MonitorFlags& flags) {
  CLI::App* echo = app.add_subcommand("echo", "Print the samples of one topic as they arrive");
  echo->add_option("TOPIC", flags.echo_topic, "Topic: " + wire::TopicNameList())
      ->required()
      ->check(CLI::Validator(ValidateTopic, "TOPIC"));
  echo->add_flag("--json", flags.echo.json,
                 "One JSON object per line: every field, enums by name, arrays nested");
  echo->add_option("--count", flags.echo.count, "Stop after N samples (default: until Ctrl-C)")
      ->check(CLI::PositiveNumber);
  AddMonitorDdsFlags(*echo, flags.dds);
  echo->footer(std::string("robot_status, harvest_event and fault start with the history a late "
                           "joiner receives. ") +
               kCommonFooter);
  return echo;
}

CLI::App* AddStatsCommand(CLI::App& app, MonitorFlags& flags) {
  CLI::App* stats = app.add_subcommand(
      "stats",
      "Per robot over a window: end-to-end target latency percentiles (from JointState), "
      "target and joint-state rates, picks and their durations, faults by code");
  stats->add_option("--seconds", flags.stats.seconds, "Length of the window")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  stats->add_flag("--json", flags.stats.json, "Print the report as one JSON object");
  AddMonitorDdsFlags(*stats, flags.dds);
  stats->footer(std::string("Latency = applied_target_latency_us of each newly applied target: "
                            "hand frame on the station -> goals on the servo bus, measured by "
                            "the robot across the two clocks (one-way, offset-corrected; the "
                            "wall clocks need not agree). ") +
                kCommonFooter);
  return stats;
}

std::string RobotFilter(const CLI::App& command, const dds::DdsFlags& flags) {
  return command.count("--robot-id") > 0 ? flags.robot_id : std::string();
}

// `foxglove` on a new participant, with the monitor's passive reader QoS.
int RunFoxgloveCommand(const CLI::App& command, const config::OperatorConfig& config,
                       MonitorFlags& flags) {
  // The configuration's certificate and host names.
  web::AccessSettings access =
      console::WebAccessSettings(config, flags.foxglove.bind_address, false);
  access.extra_origins = flags.foxglove.access.extra_origins;
  flags.foxglove.access = access;
  const dds::Participant participant = dds::MakeParticipant(flags.dds);
  InstallStopSignals();
  flags.foxglove.robot_id = RobotFilter(command, flags.dds);
  flags.foxglove.stop_requested = StopRequested;
  flags.foxglove.reader_qos = [](dds::Role role) { return MonitorReaderQos(role); };
  return foxglove_bridge::RunFoxglove(participant, flags.foxglove, std::cout);
}

// `dashboard` (read-only console page) for one robot (--robot-id, default arm1).
int RunDashboardCommand(const config::OperatorConfig& config, MonitorFlags& flags) {
  const dds::Participant participant = dds::MakeParticipant(flags.dds);
  InstallStopSignals();
  flags.dashboard.robot_id = flags.dds.robot_id.empty() ? config.robot_id() : flags.dds.robot_id;
  return dashboard::RunDashboard(participant, flags.dashboard, config, StopRequested, std::cout);
}

// Runs the parsed subcommand on a new participant.
int RunCommand(CLI::App* status, CLI::App* echo, CLI::App* stats, MonitorFlags& flags) {
  const dds::Participant participant = dds::MakeParticipant(flags.dds);
  InstallStopSignals();
  if (status->parsed()) {
    flags.status.robot_id = RobotFilter(*status, flags.dds);
    flags.status.redraw = isatty(STDOUT_FILENO) != 0;
    return RunStatus(participant, flags.status, std::cout);
  }
  if (echo->parsed()) {
    flags.echo.robot_id = RobotFilter(*echo, flags.dds);
    flags.echo.topic = *wire::ParseTopicName(flags.echo_topic);
    return RunEcho(participant, flags.echo, std::cout);
  }
  flags.stats.robot_id = RobotFilter(*stats, flags.dds);
  return RunStats(participant, flags.stats, std::cout);
}

// Lowers this process's CPU priority by `nice` before any DDS thread exists: on Linux the
// value is per thread, and threads inherit their creator's.
void YieldTheCpu(int nice) {
  if (nice == 0) return;
  errno = 0;
  const int current = getpriority(PRIO_PROCESS, 0);
  if (errno == 0 && setpriority(PRIO_PROCESS, 0, std::min(19, current + nice)) == 0) return;
  std::cerr << "handpick-monitor: cannot lower its CPU priority (" << std::strerror(errno)
            << "); running at the caller's\n";
}

}  // namespace

int RunMonitorProgram(int argc, char** argv) {
  CLI::App app{
      "handpick-monitor: read-only view of the handpick DDS domain (any number may run, "
      "anywhere on the network; it never publishes)",
      "handpick-monitor"};
  MonitorFlags flags;
  app::AddCommonFlags(app, flags.common);
  app.add_option("--nice", flags.nice,
                 "Lower the monitor's CPU priority by this much (0-19), so on a shared machine "
                 "it never delays the station or the robot; 0 keeps the caller's")
      ->check(CLI::Range(0, 19))
      ->capture_default_str();
  app.require_subcommand(0, 1);
  app.fallthrough();
  app.footer("Run 'handpick-monitor SUBCOMMAND --help' for the options of each subcommand.");
  CLI::App* status = AddStatusCommand(app, flags);
  CLI::App* echo = AddEchoCommand(app, flags);
  CLI::App* stats = AddStatsCommand(app, flags);
  const recording::RecordingCommands recording_commands =
      recording::AddRecordingCommands(app, flags.recording);
  CLI::App* foxglove = foxglove_bridge::AddFoxgloveCommand(app, flags.foxglove);
  AddMonitorDdsFlags(*foxglove, flags.dds);
  CLI::App* dashboard_app = dashboard::AddDashboardCommand(app, flags.dashboard);
  AddMonitorDdsFlags(*dashboard_app, flags.dds);
  const HarvestLogCommands log_commands = AddHarvestLogCommands(app, flags.harvest_log);
  AddMonitorDdsFlags(*log_commands.log, flags.dds);
  CLI::App* report = report::AddReportCommand(app, flags.report);
  return app::RunProgram(app, argc, argv, flags.common, [&]() {
    YieldTheCpu(flags.nice);
    const auto config = config::LoadOperatorConfig(flags.common.config_path());
    if (flags.common.print_config) return app::PrintConfig(config);
    if (app.get_subcommands().empty()) {
      std::cerr << app.help()
                << "\nhandpick-monitor: a subcommand is required: status, echo, stats, record, "
                   "replay, foxglove, dashboard, log or report\n";
      return static_cast<int>(app::kExitUsage);
    }
    if (foxglove->parsed()) return RunFoxgloveCommand(*foxglove, config, flags);
    if (dashboard_app->parsed()) return RunDashboardCommand(config, flags);
    if (report->parsed()) return report::RunReportCommand(flags.report, std::cout);
    if (log_commands.parsed()) {
      InstallStopSignals();
      return RunHarvestLogCommand(log_commands, flags.harvest_log, flags.dds,
                                  RobotFilter(*log_commands.log, flags.dds), StopRequested,
                                  std::cout);
    }
    if (recording_commands.parsed()) {
      InstallStopSignals();
      return recording::RunRecordingCommand(
          recording_commands, flags.recording,
          [](dds::Role role) { return MonitorReaderQos(role); }, StopRequested);
    }
    return RunCommand(status, echo, stats, flags);
  });
}

}  // namespace handpick::monitor
