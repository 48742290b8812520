// The evaluation of the hand pipeline as markdown sections: filters (scripted and real),
// gestures (scripted labels, real keyTaps, no-tap recordings) and robustness (frame rates,
// malformed input). handpick-hand-eval prints them; tests/operator_station/tools reuses the data
// helpers.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "operator_station/tools/captured_stream.h"
#include "operator_station/tools/filter_evaluation.h"

namespace handpick::tools {

// The 17 shared recordings' names (without .ndjson.gz).
const std::vector<std::string>& LeapRecordingNames();
// Recordings in which the operator makes no deliberate tap: every one but "wave" (three-claps
// has one service keyTap from a clap, Waiting has fingers tapping a table).
bool IsNoTapRecording(const std::string& name);

// Captures of every recording in `data_dir` (CheckLeapRecordings first).
std::vector<CapturedStream> CaptureRecordings(const std::filesystem::path& data_dir);

// One scripted capture per seed at `frame_rate_hz`, with the scripted settings of `base`.
std::vector<CapturedStream> CaptureScriptedRuns(const config::HandPipelineConfig& base,
                                                const std::vector<std::uint64_t>& seeds,
                                                double frame_rate_hz, std::uint32_t fruits);

// The shared real Leap recordings beside this source tree (../shared/data/leap): they are the
// project's shared data, not part of the clone.
std::filesystem::path DefaultLeapDataDir();

// The environment variable that points the evaluation at the recordings' folder.
inline constexpr const char* kLeapRecordingsEnv = "HANDPICK_LEAP_RECORDINGS";

// Where the recordings are: `flag` (--recordings) when given, else $HANDPICK_LEAP_RECORDINGS when
// set and not empty, else DefaultLeapDataDir().
std::filesystem::path LeapRecordingsDir(const std::string& flag);

// Throws std::invalid_argument when `data_dir` is not a folder or lacks one of the recordings,
// naming the folder, the missing files and the two ways to point at the right folder.
void CheckLeapRecordings(const std::filesystem::path& data_dir);

struct EvaluationSettings {
  std::filesystem::path data_dir = DefaultLeapDataDir();
  std::vector<std::uint64_t> filter_seeds = {1, 2, 3, 4, 5, 6, 7, 8};
  std::vector<std::uint64_t> gesture_seeds = {1, 2, 3, 4, 5};
  std::vector<double> gesture_rates_hz = {37, 49, 57, 74, 110, 115};
  std::uint32_t fruits = 6;  // double taps per scripted run
  // Real-hand taps: injected double taps of each depth × duration, one copy per seed.
  std::vector<double> tap_depths_mm = {15, 20, 25};
  std::vector<double> tap_durations_ms = {120, 170, 220};
  std::vector<std::uint64_t> tap_seeds = {1, 2, 3};
};

// What each shared recording's hand does, for the real-taps table ("waving", "turning", ...).
std::string RecordingMotion(const std::string& name);

// The filter target: `candidate` lags less than `baseline` (the seed's centred LWLR in
// real time) with no more jitter on either measure.
bool MeetsFilterTarget(const FilterScore& candidate, const FilterScore& baseline);

// Filters: one table over the scripted operator, one over the real recordings, each with the
// target check (the shipped default against the seed's centred LWLR run in real time).
std::string FilterSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                          const std::vector<CapturedStream>& recordings);
// The grid of One Euro + deadband parameters over the scripted operator, best lag first
// among the rows whose jitter is at most the seed's centred LWLR in real time.
std::string TuningSection(const config::HandPipelineConfig& base, const EvaluationSettings& s);
// Gestures: scripted double taps per frame rate, real keyTap agreement, no-tap recordings.
std::string GestureSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                           const std::vector<CapturedStream>& recordings);
// Real-hand taps: double taps injected into every recording (TapInjection), found / injected
// per recording × depth × duration, false double taps on the copies and on the untouched
// recordings (hand motion alone).
std::string TapSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                       const std::vector<CapturedStream>& recordings);
// Every injected double tap the taps section misses: where, when, the taps detected around it
// and the fingertip's own motion there (its level range and fastest step: a tracking jump).
std::string TapMissesSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                             const std::vector<CapturedStream>& recordings);
// Robustness: the mapped target's largest step per recording, malformed input counted.
std::string RobustnessSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                              const std::vector<CapturedStream>& recordings);

}  // namespace handpick::tools
