// The `record` and `replay` subcommands of handpick-monitor: their flags, and running them.
// monitor_cli.cc registers them; the stop flag and the passive reader QoS come from there.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "operator_station/monitor/recording/replay_command.h"
#include "shared/app/cli_fwd.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/qos.h"

namespace handpick::recording {

struct RecordingFlags {
  dds::DdsFlags dds;
  std::string record_path;
  std::string compression = "zstd";
  double duration_s = 0;
  std::size_t chunk_size_bytes = 1u << 20;
  std::string robot_config;  // robot config for the arm's link transforms; "" = built-in
  ReplayOptions replay;
};

struct RecordingCommands {
  CLI::App* record = nullptr;
  CLI::App* replay = nullptr;
  bool parsed() const;  // either of the two was on the command line
};

// Adds `record` and `replay` to `app`.
RecordingCommands AddRecordingCommands(CLI::App& app, RecordingFlags& flags);

// Runs whichever of the two was parsed on a new participant; returns the exit code. Throws
// at start-up (config, DDS, file) for app::RunProgram to report.
int RunRecordingCommand(const RecordingCommands& commands, RecordingFlags& flags,
                        const std::function<dds::Qos(dds::Role)>& reader_qos,
                        const std::function<bool()>& stop_requested);

}  // namespace handpick::recording
