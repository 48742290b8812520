#include "operator_station/tools/hand_evaluation_report.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "operator_station/sources/hand_source_config.h"
#include "operator_station/tools/corrupted_copy.h"
#include "operator_station/tools/gesture_evaluation.h"
#include "operator_station/tools/hand_replay.h"
#include "operator_station/tools/markdown_table.h"
#include "operator_station/tools/target_steps.h"

namespace handpick::tools {
namespace {

// `order` without the stage `name` (the other stages in their order).
std::string WithoutStage(const std::string& order, const std::string& name) {
  std::string kept;
  std::size_t start = 0;
  while (start <= order.size()) {
    const std::size_t comma = std::min(order.find(',', start), order.size());
    std::string stage = order.substr(start, comma - start);
    stage.erase(0, stage.find_first_not_of(" \t"));
    stage.erase(stage.find_last_not_of(" \t") + 1);
    if (!stage.empty() && stage != name) kept += (kept.empty() ? "" : ",") + stage;
    start = comma + 1;
  }
  return kept;
}

std::vector<EvaluationCase> ScriptedCases(const std::vector<CapturedStream>& runs) {
  std::vector<EvaluationCase> cases;
  for (const CapturedStream& run : runs) cases.push_back(ScriptedCase(run));
  return cases;
}

std::vector<EvaluationCase> RecordingCases(const config::HandPipelineConfig& base,
                                           const std::vector<CapturedStream>& recordings) {
  std::vector<EvaluationCase> cases;
  for (const CapturedStream& r : recordings) cases.push_back(RecordingCase(r, base));
  return cases;
}

std::vector<std::string> ScoreCells(const std::string& name, const FilterScore& s) {
  return {name,
          FormatNumber(s.jitter_local_mm, 3),
          FormatNumber(s.jitter_step_mm, 3),
          FormatNumber(s.lag_ms, 1),
          FormatNumber(s.overshoot_mean_mm, 2),
          FormatNumber(s.overshoot_max_mm, 2),
          fmt::format("{} / {}", s.still_frames, s.lag_windows)};
}

MarkdownTable FilterTable(const std::vector<FilterVariant>& variants,
                          const std::vector<EvaluationCase>& cases) {
  MarkdownTable table({"filter chain", "jitter: RMS dev. from ±50 ms mean (mm)",
                       "jitter: RMS step (mm)", "lag (ms)", "overshoot mean (mm)",
                       "overshoot max (mm)", "still frames / lag windows"});
  for (const FilterVariant& v : variants) {
    table.AddRow(ScoreCells(v.name, ScoreEstimator(v.estimate, cases)));
  }
  return table;
}

}  // namespace

std::filesystem::path DefaultLeapDataDir() { return HANDPICK_DEFAULT_LEAP_DATA_DIR; }

std::filesystem::path LeapRecordingsDir(const std::string& flag) {
  if (!flag.empty()) return flag;
  if (const char* env = std::getenv(kLeapRecordingsEnv); env != nullptr && *env != '\0') {
    return env;
  }
  return DefaultLeapDataDir();
}

void CheckLeapRecordings(const std::filesystem::path& data_dir) {
  std::error_code error;
  std::string missing;
  std::size_t missing_count = 0;
  for (const std::string& name : LeapRecordingNames()) {
    if (std::filesystem::is_regular_file(data_dir / (name + ".ndjson.gz"), error)) continue;
    missing += (missing.empty() ? "" : ", ") + name + ".ndjson.gz";
    ++missing_count;
  }
  if (missing_count == 0) return;
  const std::string what = !std::filesystem::is_directory(data_dir, error)
                               ? "the folder does not exist"
                               : fmt::format("{} of its {} recordings are missing: {}",
                                             missing_count, LeapRecordingNames().size(), missing);
  throw std::invalid_argument(fmt::format(
      "shared Leap recordings not found at {} ({}). They are the project's shared data, not "
      "part of the clone (by default ../shared/data/leap beside the source tree, {}): give "
      "--recordings DIR or set {}=DIR to the folder holding HandSplay-110fps.ndjson.gz ... "
      "wave.ndjson.gz",
      data_dir.string(), what, DefaultLeapDataDir().lexically_normal().string(),
      kLeapRecordingsEnv));
}

bool MeetsFilterTarget(const FilterScore& candidate, const FilterScore& baseline) {
  return candidate.lag_ms && baseline.lag_ms && *candidate.lag_ms < *baseline.lag_ms &&
         candidate.jitter_local_mm && baseline.jitter_local_mm &&
         *candidate.jitter_local_mm <= *baseline.jitter_local_mm && candidate.jitter_step_mm &&
         baseline.jitter_step_mm && *candidate.jitter_step_mm <= *baseline.jitter_step_mm;
}

namespace {

// The target on one set of cases: the shipped default against the seed's centred LWLR
// run in real time.
std::string TargetCheck(const config::HandPipelineConfig& base, const std::string& what,
                        const std::vector<EvaluationCase>& cases) {
  const FilterScore shipped = ScoreFilters(base, base.filters(), cases);
  const FilterScore seed = ScoreEstimator(SeedCentredEstimator(base), cases);
  return fmt::format(
      "Target ({}): shipped default `{}` lag {} ms vs the seed's centred LWLR in real time {} "
      "ms; jitter {} / {} mm vs {} / {} mm: **{}**\n",
      what, base.filters().order(), FormatNumber(shipped.lag_ms, 1), FormatNumber(seed.lag_ms, 1),
      FormatNumber(shipped.jitter_local_mm, 3), FormatNumber(shipped.jitter_step_mm, 3),
      FormatNumber(seed.jitter_local_mm, 3), FormatNumber(seed.jitter_step_mm, 3),
      MeetsFilterTarget(shipped, seed) ? "met" : "NOT met");
}

}  // namespace

const std::vector<std::string>& LeapRecordingNames() {
  static const std::vector<std::string> names = {"HandSplay-110fps",
                                                 "Waiting-110fps",
                                                 "brian",
                                                 "confidence-37fps",
                                                 "confidence-74fps",
                                                 "confidence2-49fps",
                                                 "confidence2",
                                                 "grab",
                                                 "gun",
                                                 "pinch-half-res",
                                                 "pinch",
                                                 "rollAndPitchCropped",
                                                 "rollAndPitchWithEntry",
                                                 "test-paddle-rightwards",
                                                 "three-claps",
                                                 "waiting-short",
                                                 "wave"};
  return names;
}

bool IsNoTapRecording(const std::string& name) { return name != "wave"; }

std::vector<CapturedStream> CaptureRecordings(const std::filesystem::path& data_dir) {
  CheckLeapRecordings(data_dir);
  std::vector<CapturedStream> captures;
  for (const std::string& name : LeapRecordingNames()) {
    CapturedStream capture = CaptureRecording(data_dir / (name + ".ndjson.gz"));
    capture.name = name;
    captures.push_back(std::move(capture));
  }
  return captures;
}

std::vector<CapturedStream> CaptureScriptedRuns(const config::HandPipelineConfig& base,
                                                const std::vector<std::uint64_t>& seeds,
                                                double frame_rate_hz, std::uint32_t fruits) {
  std::vector<CapturedStream> runs;
  for (const std::uint64_t seed : seeds) {
    config::HandSourceConfig source = base.source();
    source.set_seed(seed);
    source.mutable_scripted()->set_frame_rate_hz(frame_rate_hz);
    source.mutable_scripted()->set_fruit_count(fruits);
    runs.push_back(
        CaptureScripted(sources::ScriptedOptionsFromConfig(source, base.mapping().box())));
  }
  return runs;
}

std::string FilterSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                          const std::vector<CapturedStream>& recordings) {
  const std::vector<CapturedStream> runs = CaptureScriptedRuns(base, s.filter_seeds, 110, s.fruits);
  const std::vector<EvaluationCase> scripted = ScriptedCases(runs);
  const std::vector<EvaluationCase> real = RecordingCases(base, recordings);
  const std::vector<FilterVariant> variants = StandardFilterVariants(base);
  std::string text = fmt::format(
      "## Filters\n\n### Scripted operator ({} seeds × {} fruits, 110 fps; reference: ground "
      "truth)\n\n",
      s.filter_seeds.size(), s.fruits);
  text +=
      FilterTable(variants, scripted).ToString() + "\n" + TargetCheck(base, "scripted", scripted);
  text += fmt::format(
      "\n### Real recordings ({} files; reference: centred LWLR τ 25 ms, ±75 ms of the raw "
      "palm)\n\n",
      recordings.size());
  return text + FilterTable(variants, real).ToString() + "\n" +
         TargetCheck(base, "real recordings", real) + "\n";
}

namespace {

struct TunedRow {
  std::string name;
  FilterScore score;
};

config::FilterChainConfig OneEuroDeadband(const config::FilterChainConfig& defaults,
                                          double min_cutoff_hz, double beta,
                                          double deadband_scale) {
  config::FilterChainConfig f =
      WithOrder(defaults, deadband_scale > 0 ? "one_euro,deadband" : "one_euro");
  f.mutable_one_euro()->set_min_cutoff_hz(min_cutoff_hz);
  f.mutable_one_euro()->set_beta_per_mm(beta);
  f.mutable_deadband()->set_x_mm(2.0 * deadband_scale);
  f.mutable_deadband()->set_y_mm(1.9 * deadband_scale);
  f.mutable_deadband()->set_z_mm(1.4 * deadband_scale);
  return f;
}

std::string ScriptedGestureTable(const config::HandPipelineConfig& base,
                                 const EvaluationSettings& s, DoubleTapScore* total) {
  MarkdownTable table({"frame rate (fps)", "labelled double taps", "detected", "rate (%)",
                       "false triggers", "latency mean (ms)", "latency min … max (ms)",
                       "max frame interval (ms)"});
  for (const double rate_hz : s.gesture_rates_hz) {
    DoubleTapScore score;
    for (const CapturedStream& run :
         CaptureScriptedRuns(base, s.gesture_seeds, rate_hz, s.fruits)) {
      Accumulate(ScoreDoubleTaps(RunPipeline(base, run.frames), run.events), &score);
    }
    Accumulate(score, total);
    const auto [lo, hi] = std::minmax_element(score.latencies_ms.begin(), score.latencies_ms.end());
    double sum = 0;
    for (double l : score.latencies_ms) sum += l;
    const bool any = !score.latencies_ms.empty();
    table.AddRow({FormatNumber(rate_hz, 0), std::to_string(score.labelled),
                  std::to_string(score.detected),
                  FormatNumber(100.0 * static_cast<double>(score.detected) /
                                   static_cast<double>(std::max<std::size_t>(1, score.labelled)),
                               1),
                  std::to_string(score.false_triggers),
                  any ? FormatNumber(sum / static_cast<double>(score.latencies_ms.size()), 1) : "–",
                  any ? FormatNumber(*lo, 1) + " … " + FormatNumber(*hi, 1) : "–",
                  FormatNumber(score.max_frame_interval_ms, 1)});
  }
  return table.ToString();
}

std::string RecordingGestureTable(const config::HandPipelineConfig& base,
                                  const std::vector<CapturedStream>& recordings,
                                  std::size_t* false_double_taps) {
  MarkdownTable table({"recording", "no-tap set", "service keyTaps",
                       "… with a detected tap ±200 ms", "detected taps",
                       "… with a service keyTap ±200 ms", "detected double taps"});
  for (const CapturedStream& r : recordings) {
    const TapAgreement a =
        CompareWithServiceTaps(RunPipeline(base, r.frames), r.service_key_taps_us);
    const bool no_tap = IsNoTapRecording(r.name);
    if (no_tap) *false_double_taps += a.detected_double_taps;
    table.AddRow({r.name, no_tap ? "yes" : "no", std::to_string(a.service_taps),
                  std::to_string(a.service_taps_matched), std::to_string(a.detected_taps),
                  std::to_string(a.detected_taps_matched), std::to_string(a.detected_double_taps)});
  }
  return table.ToString();
}

// The corrupted copy of `source` replayed: what was injected against what was counted.
void MalformedInputRow(const std::filesystem::path& source, MarkdownTable* table) {
  const std::filesystem::path copy = std::filesystem::temp_directory_path() /
                                     fmt::format("handpick-eval-corrupt-{}.ndjson", ::getpid());
  const InjectedFaults faults = WriteCorruptedCopy(source, copy);
  const CapturedStream clean = CaptureRecording(source);
  const CapturedStream corrupt = CaptureRecording(copy);
  std::filesystem::remove(copy);
  table->AddRow({source.filename().string(), std::to_string(clean.frames.size()),
                 fmt::format("{} (not JSON {}, truncated {}, repeated {})", faults.total(),
                             faults.not_json, faults.truncated, faults.repeated),
                 std::to_string(corrupt.frames.size()),
                 std::to_string(corrupt.health.frames_skipped),
                 corrupt.ended_cleanly ? "yes" : "no"});
}

}  // namespace

std::string TuningSection(const config::HandPipelineConfig& base, const EvaluationSettings& s) {
  const std::vector<CapturedStream> runs = CaptureScriptedRuns(base, s.filter_seeds, 110, s.fruits);
  const std::vector<EvaluationCase> cases = ScriptedCases(runs);
  const FilterScore seed = ScoreEstimator(SeedCentredEstimator(base), cases);
  const FilterScore causal = ScoreFilters(base, WithOrder(base.filters(), "lwlr"), cases);
  std::vector<TunedRow> rows;
  for (const double min_cutoff : {0.5, 1.0, 2.0, 4.0, 8.0}) {
    for (const double beta : {0.01, 0.04, 0.1, 0.3, 1.0}) {
      for (const double scale : {0.0, 0.5, 1.0}) {
        const std::string name =
            fmt::format("min_cutoff {} Hz, beta {}, deadband ×{}", min_cutoff, beta, scale);
        rows.push_back(
            {name,
             ScoreFilters(base, OneEuroDeadband(base.filters(), min_cutoff, beta, scale), cases)});
      }
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const TunedRow& a, const TunedRow& b) {
    return a.score.lag_ms.value_or(1e9) < b.score.lag_ms.value_or(1e9);
  });
  MarkdownTable table({"One Euro (+ deadband × seed box)", "jitter dev. (mm)", "jitter step (mm)",
                       "lag (ms)", "overshoot mean (mm)", "overshoot max (mm)",
                       "still frames / lag windows"});
  table.AddRow(ScoreCells("**seed LWLR centred, in real time (the target's baseline)**", seed));
  table.AddRow(ScoreCells("LWLR causal (for comparison)", causal));
  table.AddRow(
      ScoreCells(fmt::format("shipped default `{}` (for comparison)", base.filters().order()),
                 ScoreFilters(base, base.filters(), cases)));
  std::size_t passing = 0, quiet = 0;
  for (const TunedRow& row : rows) {
    const bool quiet_enough = row.score.jitter_local_mm <= seed.jitter_local_mm &&
                              row.score.jitter_step_mm <= seed.jitter_step_mm;
    if (!quiet_enough) continue;
    if (MeetsFilterTarget(row.score, seed)) ++passing;
    if (++quiet <= 12) table.AddRow(ScoreCells(row.name, row.score));
  }
  return fmt::format(
             "## Tuning grid (scripted, {} seeds)\n\n{} of {} One Euro settings have "
             "jitter ≤ the seed's centred LWLR in real time on both measures; {} of them also "
             "lag less. The 12 with the least lag among them:\n\n",
             s.filter_seeds.size(), quiet, rows.size(), passing) +
         table.ToString() + "\n";
}

std::string GestureSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                           const std::vector<CapturedStream>& recordings) {
  DoubleTapScore total;
  std::string text = fmt::format(
      "## Gestures\n\n### Scripted double taps ({} seeds × {} fruits per frame rate, hand "
      "losses included; a detection matches a label from its first tap's start to 200 ms after "
      "its completion)\n\n",
      s.gesture_seeds.size(), s.fruits);
  text += ScriptedGestureTable(base, s, &total);
  double worst_ms = -1e9;
  for (double l : total.latencies_ms) worst_ms = std::max(worst_ms, l);
  text += fmt::format(
      "\nAll rates: {} of {} detected ({:.2f} %), {} false triggers, latest detection {} ms "
      "after the labelled completion (negative = before it: the tap completes when the fingertip "
      "has come back up enough to show the dip, before it is fully up).\n",
      total.detected, total.labelled,
      100.0 * static_cast<double>(total.detected) /
          static_cast<double>(std::max<std::size_t>(1, total.labelled)),
      total.false_triggers,
      FormatNumber(total.latencies_ms.empty() ? std::nullopt : std::optional(worst_ms), 1));
  std::size_t false_double_taps = 0;
  text +=
      "\n### Real recordings against the Leap service's keyTap (a reference, not ground "
      "truth)\n\n";
  text += RecordingGestureTable(base, recordings, &false_double_taps);
  return text + fmt::format("\nDouble taps detected on the no-tap recordings: **{}**\n\n",
                            false_double_taps);
}

std::string RecordingMotion(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> motions = {
      {"HandSplay", "spreading, closing"},
      {"Waiting", "fingers drumming"},
      {"confidence", "moving"},
      {"grab", "grabbing"},
      {"gun", "finger gun"},
      {"pinch", "pinching"},
      {"rollAndPitch", "turning"},
      {"test-paddle", "paddling"},
      {"three-claps", "clapping"},
      {"waiting", "resting"},
      {"wave", "waving"},
      {"brian", "moving"}};
  for (const auto& [prefix, motion] : motions) {
    if (name.rfind(prefix, 0) == 0) return motion;
  }
  return "–";
}

namespace {

std::string FoundCell(const InjectedTapScore& score) {
  return fmt::format("{} / {}", score.found, score.injected);
}

// The lowest found share among `scores` as "P % (name, found / injected)".
std::string Lowest(const std::vector<std::pair<std::string, InjectedTapScore>>& scores) {
  const std::pair<std::string, InjectedTapScore>* lowest = nullptr;
  for (const auto& named : scores) {
    if (named.second.injected > 0 &&
        (lowest == nullptr || FoundPercent(named.second) < FoundPercent(lowest->second))) {
      lowest = &named;
    }
  }
  return lowest == nullptr ? "–"
                           : fmt::format("{:.1f} % ({}, {})", FoundPercent(lowest->second),
                                         lowest->first, FoundCell(lowest->second));
}

}  // namespace

std::string TapSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                       const std::vector<CapturedStream>& recordings) {
  const TapEvaluation e =
      EvaluateInjectedTaps(base, recordings, {s.tap_depths_mm, s.tap_durations_ms, s.tap_seeds});
  std::vector<std::string> headers = {"recording", "hand motion"};
  headers.insert(headers.end(), e.cell_names.begin(), e.cell_names.end());
  for (const char* h : {"found (%)", "false double taps (copies)", "double taps (untouched)"}) {
    headers.push_back(h);
  }
  MarkdownTable table(headers);
  std::vector<std::pair<std::string, InjectedTapScore>> per_recording, per_cell;
  std::size_t without_taps = 0;
  for (const TapEvaluation::Row& row : e.rows) {
    std::vector<std::string> cells = {row.recording, RecordingMotion(row.recording)};
    for (const InjectedTapScore& cell : row.cells) cells.push_back(FoundCell(cell));
    cells.push_back(FormatNumber(FoundPercent(row.all), 1));
    cells.push_back(std::to_string(row.all.false_double_taps));
    cells.push_back(std::to_string(row.untouched_double_taps));
    table.AddRow(cells);
    per_recording.emplace_back(row.recording, row.all);
    if (row.all.injected == 0) ++without_taps;
  }
  std::vector<std::string> all = {"**all**", ""};
  for (std::size_t i = 0; i < e.cells.size(); ++i) {
    all.push_back(FoundCell(e.cells[i]));
    per_cell.emplace_back(e.cell_names[i], e.cells[i]);
  }
  all.push_back(FormatNumber(FoundPercent(e.all), 1));
  all.push_back(std::to_string(e.all.false_double_taps));
  all.push_back(std::to_string(e.untouched_double_taps));
  table.AddRow(all);
  std::string seeds;
  for (const std::uint64_t seed : s.tap_seeds) {
    seeds += (seeds.empty() ? "" : " ") + std::to_string(seed);
  }
  return fmt::format(
             "## Real-hand taps\n\nIndex-finger double taps injected into each recording: the "
             "fingertip dips along the palm normal (sin² profile) and returns, two taps {:g}–{:g} "
             "ms apart onset to onset, up to {} double taps per copy inside hand tracks, spaced "
             "the refractory time + 300 ms; {} copies (seeds {}) per cell; found / injected.\n\n",
             TapInjection{}.min_interval_ms, TapInjection{}.max_interval_ms,
             TapInjection{}.double_taps, s.tap_seeds.size(), seeds) +
         table.ToString() +
         fmt::format(
             "\nFound: **{} of {} ({:.1f} %)**; lowest per recording: **{}**; lowest per depth × "
             "duration: **{}**; false double taps on the copies: **{}**, on the untouched "
             "recordings (hand motion alone): **{}**; recordings with no room for a double tap: "
             "{}\n\n",
             e.all.found, e.all.injected, FoundPercent(e.all), Lowest(per_recording),
             Lowest(per_cell), e.all.false_double_taps, e.untouched_double_taps, without_taps);
}

std::string TapMissesSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                             const std::vector<CapturedStream>& recordings) {
  const TapEvaluation e =
      EvaluateInjectedTaps(base, recordings, {s.tap_depths_mm, s.tap_durations_ms, s.tap_seeds});
  const double jump_mm_s = base.gestures().max_tap_speed_mm_s();
  MarkdownTable table({"recording", "depth, duration", "seed", "first onset (s)",
                       "taps detected (ms from the onset)", "fingertip's own range (mm)",
                       "fastest step, tap included (mm/s)"});
  std::size_t jumps = 0, own_motion = 0;
  for (const TapEvaluation::Miss& m : e.misses) {
    std::string taps;
    for (const double t_ms : m.tap.taps_ms)
      taps += fmt::format("{}{:+.0f}", taps.empty() ? "" : " ", t_ms);
    const bool jump = m.tap.fastest_step_mm_s > jump_mm_s;
    if (jump) ++jumps;
    if (!jump && m.tap.own_range_mm >= s.tap_depths_mm.front()) ++own_motion;
    table.AddRow({m.recording, m.cell, std::to_string(m.tap.seed),
                  FormatNumber(static_cast<double>(m.tap.start_us) * 1e-6, 3),
                  taps.empty() ? "none" : taps, FormatNumber(m.tap.own_range_mm, 1),
                  FormatNumber(m.tap.fastest_step_mm_s, 0) + (jump ? " (jump)" : "")});
  }
  return fmt::format(
             "## Missed injected double taps ({} of {}; seeds as the taps section)\n\nThe "
             "fingertip's own motion is that of the untouched recording over the double tap "
             "(the fingertip's level along the palm normal, relative to the palm); the fastest "
             "step "
             "is that of the copy, the taps included. A step faster than max_tap_speed_mm_s ({:g} "
             "mm/s) is a tracking jump: no tap spans one. "
             "{} misses span a tracking jump; {} others lie on own fingertip motion of at "
             "least the shallowest tap ({:g} mm).\n\n",
             e.misses.size(), e.all.injected, jump_mm_s, jumps, own_motion,
             s.tap_depths_mm.front()) +
         table.ToString() + "\n";
}

std::string RobustnessSection(const config::HandPipelineConfig& base, const EvaluationSettings& s,
                              const std::vector<CapturedStream>& recordings) {
  config::HandPipelineConfig ungated = base;
  ungated.mutable_filters()->set_order(WithoutStage(base.filters().order(), "speed_gate"));
  const double bound_m_s = MaxMappingGain(base.mapping()) * kMaxHandSpeedMmS * 1e-3;
  MarkdownTable steps({"recording", "frames", "fps", "hand tracks", "max target step (mm)",
                       "at frame interval (ms)", "max target speed (m/s)",
                       "… without the speed gate (m/s)", "max frame interval in a track (ms)",
                       "skipped lines"});
  std::size_t above_bound = 0;
  for (const CapturedStream& r : recordings) {
    const TargetSteps t = MeasureTargetSteps(RunPipeline(base, r.frames));
    const TargetSteps u = MeasureTargetSteps(RunPipeline(ungated, r.frames));
    if (t.max_speed_m_s > bound_m_s) ++above_bound;
    steps.AddRow({r.name, std::to_string(r.frames.size()), FormatNumber(r.nominal_frame_rate_hz, 0),
                  std::to_string(t.tracks), FormatNumber(t.max_step_mm, 1),
                  FormatNumber(t.max_step_interval_ms, 1), FormatNumber(t.max_speed_m_s, 2),
                  FormatNumber(u.max_speed_m_s, 2), FormatNumber(t.max_interval_ms, 1),
                  std::to_string(r.health.frames_skipped)});
  }
  MarkdownTable malformed({"recording", "frames (clean)", "faults injected", "frames delivered",
                           "lines skipped (counted)", "read to the end"});
  MalformedInputRow(s.data_dir / "wave.ndjson.gz", &malformed);
  MalformedInputRow(s.data_dir / "confidence-37fps.ndjson.gz", &malformed);
  return fmt::format("## Robustness\n\n### Mapped target steps (default pipeline `{}`)\n\n",
                     base.filters().order()) +
         steps.ToString() +
         fmt::format(
             "\nPhysical bound: max mapping gain {:.2f} × hand {:.0f} m/s = {:.1f} m/s; "
             "recordings above it: **{}**\n",
             MaxMappingGain(base.mapping()), kMaxHandSpeedMmS * 1e-3, bound_m_s, above_bound) +
         "\n### Malformed input\n\n" + malformed.ToString() + "\n";
}

}  // namespace handpick::tools
