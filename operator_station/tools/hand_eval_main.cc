// handpick-hand-eval: evaluates the configured hand pipeline and prints markdown tables:
// filters (scripted ground truth and real recordings), gestures (scripted labels, the Leap
// service's keyTaps, no-tap recordings) and robustness (target steps, malformed input).
//   handpick-hand-eval [--config FILE] [--recordings DIR] [--section NAME]... [--tap-seeds S...]
// The recordings are the project's shared data, not part of the clone: --recordings DIR, else
// $HANDPICK_LEAP_RECORDINGS, else ../shared/data/leap beside the source tree.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "operator_station/tools/hand_evaluation_report.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App cli{"Evaluates the hand pipeline's filters and gestures (markdown tables)",
               "handpick-hand-eval"};
  app::CommonFlags common;
  tools::EvaluationSettings settings;
  std::string recordings_flag;
  std::vector<std::string> sections = {"filters", "gestures", "taps", "robustness"};
  app::AddCommonFlags(cli, common);
  cli.add_option("--recordings,--data-dir", recordings_flag,
                 fmt::format("Folder of the 17 shared Leap recordings (*.ndjson.gz), the "
                             "project's shared data outside the clone; default ${} if set, else "
                             "{}",
                             tools::kLeapRecordingsEnv,
                             tools::DefaultLeapDataDir().lexically_normal().string()));
  cli.add_option("--section", sections,
                 "Sections to print: filters, tuning, gestures, taps (double taps injected into "
                 "the real recordings), tap-misses (each one the taps section misses, and why), "
                 "robustness")
      ->check(CLI::IsMember({"filters", "tuning", "gestures", "taps", "tap-misses", "robustness"}))
      ->capture_default_str();
  cli.add_option("--filter-seeds", settings.filter_seeds, "Scripted seeds of the filter tables");
  cli.add_option("--gesture-seeds", settings.gesture_seeds, "Scripted seeds per frame rate");
  cli.add_option("--fruits", settings.fruits, "Fruits (double taps) per scripted run")
      ->check(CLI::Range(1, 1000));
  cli.add_option("--tap-depths", settings.tap_depths_mm, "Injected tap depths (mm), taps section")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  cli.add_option("--tap-durations", settings.tap_durations_ms,
                 "Injected tap durations (ms, down and up), taps section")
      ->check(CLI::Range(20.0, 1000.0))
      ->capture_default_str();
  cli.add_option("--tap-seeds", settings.tap_seeds, "Injection seeds (copies) per table cell")
      ->capture_default_str();
  return app::RunProgram(cli, argc, argv, common, [&]() -> int {
    const config::OperatorConfig config = config::LoadOperatorConfig(common.config_path());
    if (common.print_config) return app::PrintConfig(config);
    settings.data_dir = tools::LeapRecordingsDir(recordings_flag);
    const bool needs_recordings = std::any_of(sections.begin(), sections.end(),
                                              [](const std::string& s) { return s != "tuning"; });
    const std::vector<tools::CapturedStream> recordings =
        needs_recordings ? tools::CaptureRecordings(settings.data_dir)
                         : std::vector<tools::CapturedStream>{};
    for (const std::string& section : sections) {
      if (section == "filters")
        std::cout << tools::FilterSection(config.hand(), settings, recordings);
      if (section == "tuning") std::cout << tools::TuningSection(config.hand(), settings);
      if (section == "gestures")
        std::cout << tools::GestureSection(config.hand(), settings, recordings);
      if (section == "taps") std::cout << tools::TapSection(config.hand(), settings, recordings);
      if (section == "tap-misses") {
        std::cout << tools::TapMissesSection(config.hand(), settings, recordings);
      }
      if (section == "robustness") {
        std::cout << tools::RobustnessSection(config.hand(), settings, recordings);
      }
      std::cout.flush();
    }
    return app::kExitOk;
  });
}
