// handpick-hand: the configured hand pipeline over Leap recordings (or the scripted operator)
// as fast as possible, one JSON line per frame and a summary line per input.
//   handpick-hand FILE... [--summary-only] [--config FILE]
//   handpick-hand --source scripted [--fruits N] [--seed N]
// Exit code 1 when an input cannot be read (the others are still processed).
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "operator_station/sources/hand_source_config.h"
#include "operator_station/sources/recording_source.h"
#include "operator_station/sources/scripted_operator.h"
#include "operator_station/tools/hand_replay.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"

namespace handpick::tools {
namespace {

struct Request {
  app::CommonFlags common;
  std::vector<std::string> files;
  std::string source = "files";
  bool summary_only = false;
  std::optional<unsigned> fruits;
  std::optional<std::uint64_t> seed;
};

// Runs a fresh pipeline over `source` and prints its lines; false when the source failed.
bool RunOne(sources::HandSourceInterface& source, const std::string& name,
            const config::HandPipelineConfig& config, bool summary_only) {
  hand::HandPipeline pipeline(config);
  ReplaySummary summary = Replay(source, pipeline, [&](const hand::HandPipelineOutput& out) {
    if (!summary_only) std::cout << FrameJson(out).dump() << '\n';
  });
  summary.file = name;
  std::cout << SummaryJson(summary).dump() << std::endl;
  if (summary.read_failed) {
    std::cerr << "handpick-hand: " << name << ": reading stopped early: " << summary.last_error
              << "\n";
  }
  return !summary.read_failed;
}

int RunScripted(const Request& request, config::HandPipelineConfig config) {
  config.mutable_source()->set_realtime(false);
  config.mutable_source()->set_loop(false);
  if (request.seed) config.mutable_source()->set_seed(*request.seed);
  if (request.fruits) config.mutable_source()->mutable_scripted()->set_fruit_count(*request.fruits);
  sources::ScriptedOperator source(
      sources::ScriptedOptionsFromConfig(config.source(), config.mapping().box()));
  return RunOne(source, "scripted", config, request.summary_only) ? app::kExitOk
                                                                  : app::kExitFailure;
}

// Each file with a fresh pipeline; an unreadable file is reported and the rest still run.
int RunFiles(const Request& request, const config::HandPipelineConfig& config) {
  if (request.files.empty()) {
    throw std::invalid_argument("give one or more recording files, or --source scripted");
  }
  bool all_read = true;
  for (const std::string& file : request.files) {
    std::optional<sources::RecordingSource> source;
    try {
      source.emplace(sources::RecordingSourceOptions{file, sources::HandPreference::kPreferRight,
                                                     /*realtime=*/false, /*loop=*/false});
    } catch (const std::runtime_error& e) {
      std::cerr << "handpick-hand: cannot read " << file << ": " << e.what() << "\n";
      all_read = false;
      continue;
    }
    all_read = RunOne(*source, file, config, request.summary_only) && all_read;
  }
  return all_read ? app::kExitOk : app::kExitFailure;
}

void AddFlags(CLI::App& cli, Request& request) {
  // A missing file is a usage error (exit 2), as in operator_station; one that cannot be read
  // is reported at run time and the other files still run.
  cli.add_option("files", request.files,
                 "Leap recordings: .ndjson.gz, .ndjson, or files written by the recorder")
      ->check(CLI::ExistingFile);
  cli.add_option("--source", request.source, "\"files\" (the FILE arguments) or \"scripted\"")
      ->check(CLI::IsMember({"files", "scripted"}))
      ->capture_default_str();
  cli.add_flag("--summary-only", request.summary_only, "Print only the summary line per input");
  cli.add_option("--fruits", request.fruits, "Scripted operator: number of fruits to visit")
      ->check(CLI::Range(1, 1000));
  cli.add_option("--seed", request.seed, "Scripted operator: seed of the script");
}

}  // namespace
}  // namespace handpick::tools

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App cli{"Runs the configured hand pipeline over Leap recordings or the scripted operator",
               "handpick-hand"};
  tools::Request request;
  app::AddCommonFlags(cli, request.common);
  tools::AddFlags(cli, request);
  return app::RunProgram(cli, argc, argv, request.common, [&]() -> int {
    const config::OperatorConfig config = config::LoadOperatorConfig(request.common.config_path());
    if (request.common.print_config) return app::PrintConfig(config);
    if (request.source == "scripted") {
      if (!request.files.empty()) throw std::invalid_argument("--source scripted takes no files");
      return tools::RunScripted(request, config.hand());
    }
    return tools::RunFiles(request, config.hand());
  });
}
