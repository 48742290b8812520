#include "operator_station/monitor/recording/recording_cli.h"

#include <CLI/CLI.hpp>
#include <optional>

#include "operator_station/monitor/recording/record_command.h"
#include "shared/config/config_loader.h"
#include "shared/kinematics/arm_model.h"

namespace handpick::recording {
namespace {

constexpr const char* kDdsFooter =
    "Every option goes before or after the subcommand. Logs and progress go to stderr.";

CLI::App* AddRecord(CLI::App& app, RecordingFlags& flags) {
  CLI::App* record = app.add_subcommand(
      "record",
      "Record every handpick topic of the domain to an MCAP file (protobuf schemas, chunked, "
      "indexed), plus the arm's link transforms (/<robot>/tf) and faults as logs (/<robot>/log)");
  record->add_option("FILE", flags.record_path, "Output file, e.g. session.mcap")->required();
  record->add_option("--compression", flags.compression, "Chunk compression")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  record->add_option("--duration", flags.duration_s, "Stop after S seconds (default: Ctrl-C)")
      ->check(CLI::PositiveNumber);
  record
      ->add_option("--chunk-size", flags.chunk_size_bytes,
                   "Uncompressed bytes per chunk (chunks are also closed every second)")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 30))
      ->capture_default_str();
  record
      ->add_option("--robot-config", flags.robot_config,
                   "Robot config whose arm gives the link transforms (default: built-in)")
      ->check(CLI::ExistingFile);
  dds::AddDdsFlags(*record, flags.dds);
  record->get_option("--robot-id")
      ->description("only this robot (also from HANDPICK_ROBOT_ID); default: every robot")
      ->default_str("");
  record->footer(std::string("Ctrl-C or SIGTERM finishes the file; a killed recorder leaves a "
                             "file whose complete chunks (at most ~1 s lost) stay readable. ") +
                 kDdsFooter);
  return record;
}

CLI::App* AddReplay(CLI::App& app, RecordingFlags& flags) {
  CLI::App* replay = app.add_subcommand(
      "replay",
      "Republish a recording's telemetry (hand frames, joint state, status, harvest events, "
      "faults) on DDS at the recorded pace");
  replay->add_option("FILE", flags.replay.path, "An MCAP file from 'record'")
      ->required()
      ->check(CLI::ExistingFile);
  replay->add_option("--rate", flags.replay.rate, "Speed factor (2 = twice as fast)")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
  replay->add_flag("--loop", flags.replay.loop, "Start over at the end until Ctrl-C");
  replay->add_flag("--with-commands", flags.replay.with_commands,
                   "Also republish targets, gestures and operator commands (drives robots!)");
  dds::AddDdsFlags(*replay, flags.dds);
  replay->footer(kDdsFooter);
  return replay;
}

kinematics::ArmModel ArmOf(const std::string& robot_config) {
  std::optional<std::filesystem::path> path;
  if (!robot_config.empty()) path = robot_config;
  return kinematics::ArmModel::FromConfig(config::LoadRobotConfig(path).arm());
}

}  // namespace

bool RecordingCommands::parsed() const { return record->parsed() || replay->parsed(); }

RecordingCommands AddRecordingCommands(CLI::App& app, RecordingFlags& flags) {
  return RecordingCommands{AddRecord(app, flags), AddReplay(app, flags)};
}

int RunRecordingCommand(const RecordingCommands& commands, RecordingFlags& flags,
                        const std::function<dds::Qos(dds::Role)>& reader_qos,
                        const std::function<bool()>& stop_requested) {
  const dds::Participant participant = dds::MakeParticipant(flags.dds);
  if (commands.replay->parsed()) return RunReplay(participant, flags.replay, stop_requested);
  RecordOptions options{
      .path = flags.record_path,
      .writer = {.compression = *mcap::ParseCompression(flags.compression),
                 .chunk_size_bytes = flags.chunk_size_bytes},
      .duration_s = flags.duration_s,
      .robot_id = commands.record->count("--robot-id") > 0 ? flags.dds.robot_id : std::string(),
      .reader_qos = reader_qos};
  return RunRecord(participant, options, ArmOf(flags.robot_config), stop_requested);
}

}  // namespace handpick::recording
