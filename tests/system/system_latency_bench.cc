// End-to-end latency of the running system: a hand frame captured by the station's source ->
// the goal written to the servo bus by robot_server, across the two real processes over DDS
// on loopback, with the scripted operator at 120 frames/s (no picks, so the arm tracks the
// whole time). In the same run, the floor: the bare TargetPose writer -> reader pair
// (handpick_dds_latency_floor, target QoS). Prints a table, or --json.
//   handpick_system_latency [--seconds 30] [--rate 120] [--floor-seconds 10]
//                           [--hardware sim|virtual-bus] [--json]
// With --compare-harvest-log: the pipeline alone, robot_server without its harvest log and with
// it, in --rounds (3) pairs (off, on, off, on, ...), and the median of the pairs' latency
// ratios (on / off).
// With --compare-camera: the same with handpick-camera (test source) and a recorder of its
// frames running next to the pipeline, and without; --no-recorder leaves the recorder out,
// --camera-viewer adds the live WebRTC stream to the dashboard's page in headless Chromium
// (tests/js/camera_view.mjs) when on.
// --keep-cpus-awake: every run beside a SCHED_IDLE spinner on each CPU (testing::AwakeCpus), so
// a halted virtual CPU's wake-up is not part of the figure.
#include <fmt/format.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "shared/app/thread_priority.h"
#include "tests/robot_server/camera/camera_rig.h"
#include "tests/support/built_program.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/realtime_class.h"
#include "tests/support/system_launch.h"

namespace {

using namespace handpick;
using namespace handpick::system_testing;
using namespace std::chrono_literals;
using nlohmann::json;

struct BenchOptions {
  double seconds = 30;  // of tracking at the frame rate
  double rate_hz = 120;
  double floor_seconds = 10;
  std::string hardware = "sim";
  bool json = false;
  bool compare_harvest_log = false;
  bool compare_camera = false;
  bool camera_viewer = false;
  bool camera_recorder = true;
  bool keep_cpus_awake = false;
  int rounds = 3;                                         // off/on pairs of a comparison
  int realtime_priority = app::kServiceRealtimePriority;  // of robot_server and the station
};

// The targets of the issue, on loopback, and the seed's figure for comparison.
constexpr double kTargetP50Ms = 0.5;
constexpr double kTargetP99Ms = 2.0;
constexpr double kTargetAddedP50Ms = 0.3;
constexpr double kSeedMeanMs = 74.4;
// Auto-start (robot seen, ready pose reached, tracking on) before the hand starts, seconds.
constexpr double kAutoStartAllowanceS = 10;

struct Latency {
  double p50_ms = 0, p99_ms = 0, max_ms = 0;
  std::size_t samples = 0;
};

// The scripted operator taps twice at each fruit; with PINCH as the harvest gesture those taps
// start no pick and the arm tracks the whole run. The harvest-log comparison keeps the taps, so
// the log has picks to write.
std::string OperatorConfig(const BenchOptions& o) {
  return fmt::format(
      "hand {{ source {{ scripted {{ frame_rate_hz: {} hand_loss_probability: 0 }} }}\n"
      "       gestures {{ harvest_gesture: {} }} }}\n",
      o.rate_hz, o.compare_harvest_log ? "DOUBLE_TAP" : "PINCH");
}

// Runs robot_server + operator_station; the station's JSON summary.
json RunPipeline(const BenchOptions& o, std::uint32_t domain, bool harvest_log = true) {
  // A state folder of this run: a pick the last run's stop interrupted would hold the arm.
  const auto state = TestDirectory() / ("bench-state-" + std::to_string(domain));
  std::filesystem::remove_all(state);
  const std::string priority = std::to_string(o.realtime_priority);
  std::vector<std::string> robot_args = {"--state-dir", state.string(), "--realtime-priority",
                                         priority};
  if (!harvest_log) robot_args.push_back("--no-harvest-log");
  std::unique_ptr<ChildProcess> bus;
  if (o.hardware == "virtual-bus") {
    const auto link = TestDirectory() / "bench-dxl-link";
    bus = StartVirtualBus(link);
    robot_args.insert(robot_args.end(), {"--hardware", "dynamixel:" + link.string()});
  }
  auto robot = StartRobot(domain, "bench-arm", robot_args);
  const std::string config = WriteTestFile("operator-bench.pbtxt", OperatorConfig(o)).string();
  const int fruits = std::min(1000, static_cast<int>(o.seconds) + 5);  // more than it can visit
  auto station =
      StartStation(domain, "bench-arm",
                   {"--config", config, "--fruits", std::to_string(fruits), "--auto-start",
                    "--json", "--duration", fmt::format("{}", o.seconds + kAutoStartAllowanceS),
                    "--realtime-priority", priority});
  const auto summary =
      ReadJsonLine(*station, std::chrono::seconds(static_cast<int>(o.seconds) + 120));
  station->WaitForExit(10s);
  Stop(*robot, 15s);
  if (bus) Stop(*bus, 10s);
  if (!summary) throw std::runtime_error("operator_station printed no session summary");
  return *summary;
}

json RunFloor(const BenchOptions& o, std::uint32_t domain) {
  ChildProcess floor(handpick::testing::BuiltProgram(HANDPICK_LATENCY_FLOOR_PROGRAM),
                     WithDds({"--rate", fmt::format("{}", o.rate_hz), "--seconds",
                              fmt::format("{}", o.floor_seconds), "--json"},
                             domain));
  while (floor.ReadLine(std::chrono::seconds(static_cast<int>(o.floor_seconds) + 120))) {
  }
  if (floor.WaitForExit(10s) != 0) {
    throw std::runtime_error("handpick_dds_latency_floor failed: " + floor.output());
  }
  return json::parse(floor.output());
}

Latency PipelineLatency(const json& summary) {
  const json& l = summary.at("latency_ms");
  return {l.at("p50"), l.at("p99"), l.at("max"), l.at("samples")};
}

Latency FloorLatency(const json& floor) {
  const json& d = floor.at("dds_target_pose");
  return {d.at("p50_us").get<double>() / 1000, d.at("p99_us").get<double>() / 1000,
          d.at("max_us").get<double>() / 1000, d.at("received")};
}

json ToJson(const Latency& l) {
  return {{"p50_ms", l.p50_ms}, {"p99_ms", l.p99_ms}, {"max_ms", l.max_ms}, {"samples", l.samples}};
}

void Report(const BenchOptions& o, const json& summary, const Latency& pipe, const Latency& floor) {
  const double streamed_s = summary.at("frames").get<double>() / o.rate_hz;
  const double added_p50 = pipe.p50_ms - floor.p50_ms;
  const bool met = pipe.samples > 0 && pipe.p50_ms <= kTargetP50Ms && pipe.p99_ms <= kTargetP99Ms &&
                   added_p50 <= kTargetAddedP50Ms;
  if (o.json) {
    const json report = {{"rate_hz", o.rate_hz},
                         {"streamed_s", streamed_s},
                         {"hardware", o.hardware},
                         {"realtime_priority", o.realtime_priority},
                         {"keep_cpus_awake", o.keep_cpus_awake},
                         {"pipeline", ToJson(pipe)},
                         {"dds_floor", ToJson(floor)},
                         {"added_p50_ms", added_p50},
                         {"added_p99_ms", pipe.p99_ms - floor.p99_ms},
                         {"targets_met", met},
                         {"seed_mean_ms", kSeedMeanMs},
                         {"station_summary", summary}};
    std::printf("%s\n", report.dump().c_str());
    return;
  }
  std::printf(
      "end-to-end latency, hand frame captured -> goal on the servo bus (%s, "
      "--realtime-priority %d%s)\n",
      o.hardware.c_str(), o.realtime_priority, o.keep_cpus_awake ? ", CPUs kept awake" : "");
  std::printf("%.0f frames/s streamed for %.1f s; floor %.1f s\n", o.rate_hz, streamed_s,
              o.floor_seconds);
  std::printf("%-28s %8s %9s %9s %9s\n", "", "samples", "p50 ms", "p99 ms", "max ms");
  auto row = [](const char* name, const Latency& l) {
    std::printf("%-28s %8zu %9.3f %9.3f %9.3f\n", name, l.samples, l.p50_ms, l.p99_ms, l.max_ms);
  };
  row("system (station summary)", pipe);
  row("dds floor (TargetPose)", floor);
  std::printf("%-28s %8s %+9.3f %+9.3f %+9.3f\n", "system - floor", "", added_p50,
              pipe.p99_ms - floor.p99_ms, pipe.max_ms - floor.max_ms);
  std::printf(
      "targets p50 <= %.1f ms, p99 <= %.1f ms, added p50 <= %.1f ms: %s "
      "(seed stop-and-wait mean: %.1f ms)\n",
      kTargetP50Ms, kTargetP99Ms, kTargetAddedP50Ms, met ? "met" : "NOT met", kSeedMeanMs);
}

// The median of `values` (not empty).
double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// The pipeline in o.rounds pairs of runs, the condition off then on, so drift of a noisy
// machine falls on both, and the ratio of the latencies (on / off) per pair. The figure is the
// median of the pairs' ratios: one stalled run (a p99 of several ms, seen once in about ten
// runs here) moves it by one rank instead of making a mean meaningless. `run(domain, on)`
// returns the station's summary of one run.
int CompareAlternately(const BenchOptions& o, const char* condition,
                       const std::function<json(std::uint32_t, bool)>& run) {
  json runs = json::array();
  std::vector<double> p50_ratios, p99_ratios;
  Latency off;
  for (int round = 0; round < 2 * o.rounds; ++round) {
    const bool on = round % 2 == 1;
    const json summary = run(handpick::testing::TestDomain(round), on);
    const Latency l = PipelineLatency(summary);
    if (l.samples == 0) throw std::runtime_error("a run measured no latency");
    runs.push_back(
        {{condition, on}, {"latency", ToJson(l)}, {"fruits_picked", summary.at("fruits_picked")}});
    if (!o.json) {
      const std::string pair =
          on ? fmt::format("  pair {}: p99 x{:.2f}", round / 2 + 1, l.p99_ms / off.p99_ms) : "";
      std::printf("%s %-3s  p50 %.3f ms  p99 %.3f ms  (%zu samples, %d picked)%s\n", condition,
                  on ? "on" : "off", l.p50_ms, l.p99_ms, l.samples,
                  summary.at("fruits_picked").get<int>(), pair.c_str());
    }
    if (!on) {
      off = l;
      continue;
    }
    p50_ratios.push_back(l.p50_ms / off.p50_ms);
    p99_ratios.push_back(l.p99_ms / off.p99_ms);
  }
  const double p50 = Median(p50_ratios), p99 = Median(p99_ratios);
  if (o.json) {
    std::printf("%s\n", json({{"runs", runs},
                              {"realtime_priority", o.realtime_priority},
                              {"keep_cpus_awake", o.keep_cpus_awake},
                              {"pair_p99_ratios_on_off", p99_ratios},
                              {"p50_ratio_on_off", p50},
                              {"p99_ratio_on_off", p99}})
                            .dump()
                            .c_str());
  } else {
    std::printf(
        "on / off: p50 x%.2f, p99 x%.2f (medians of %d pairs; robot_server and the station at "
        "--realtime-priority %d%s)\n",
        p50, p99, o.rounds, o.realtime_priority, o.keep_cpus_awake ? "; CPUs kept awake" : "");
  }
  return 0;
}

// Latency with the robot's harvest log off and on.
int CompareHarvestLog(const BenchOptions& o) {
  return CompareAlternately(
      o, "harvest_log", [&](std::uint32_t domain, bool on) { return RunPipeline(o, domain, on); });
}

// The dashboard's page in headless Chromium playing the camera's live stream (WebRTC), once
// its frames advance; throws when it does not play within 90 s.
std::unique_ptr<ChildProcess> StartViewer(std::uint32_t domain,
                                          camera_testing::Dashboard* dashboard) {
  if (const auto reason = camera_testing::BrowserUnavailable())
    throw std::runtime_error("--camera-viewer: " + *reason);
  *dashboard = camera_testing::StartDashboard(domain, "bench-arm");
  if (dashboard->url.empty()) throw std::runtime_error("the dashboard printed no URL");
  auto browser =
      camera_testing::StartBrowserScript({"--dashboard", dashboard->url, "--watch", "1000"});
  std::string failure;
  const auto playing = camera_testing::BrowserStep(*browser, "playing", 90s, &failure);
  if (!playing || !(*playing)["advanced"].get<bool>())
    throw std::runtime_error("the camera's stream did not play in the page: " + failure);
  return browser;
}

// Latency with the camera process (test source, 640x480 at 30 fps, frames on DDS and a
// recorder taking them) off and on, on the same machine as robot_server and the station.
int CompareCamera(const BenchOptions& o) {
  return CompareAlternately(o, "camera", [&](std::uint32_t domain, bool on) {
    std::unique_ptr<ChildProcess> camera, recorder, browser;
    camera_testing::Dashboard dashboard;
    if (on) {
      // At the priority of its systemd unit (deploy/systemd/handpick-camera.service: Nice=10),
      // as on the robot: the camera yields the cores to the control path.
      std::vector<std::string> args = {"-n", "10",
                                       handpick::testing::BuiltProgram(HANDPICK_CAMERA_PROGRAM)};
      const std::vector<std::string> camera_args =
          WithDds({"--test-source", "--robot-id", "bench-arm", "--log-level", "warn"}, domain);
      args.insert(args.end(), camera_args.begin(), camera_args.end());
      camera = std::make_unique<ChildProcess>("/usr/bin/nice", args);
      const auto file = TestDirectory() / ("bench-camera-" + std::to_string(domain) + ".mcap");
      if (o.camera_recorder)
        recorder = StartMonitor(domain, {"record", file.string(), "--log-level", "warn"});
      if (o.camera_viewer) browser = StartViewer(domain, &dashboard);
    }
    const json summary = RunPipeline(o, domain, true);
    if (browser) browser->CloseStdin(), browser->WaitForExit(20s);
    if (dashboard.process) Stop(*dashboard.process, 10s);
    if (recorder) Stop(*recorder, 10s);
    if (camera) Stop(*camera, 10s);
    return summary;
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"handpick end-to-end latency over the two real processes",
               "handpick_system_latency"};
  BenchOptions o;
  app.add_option("--seconds", o.seconds, "Tracking time at the frame rate")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--rate", o.rate_hz, "Scripted hand frame rate, frames/s")
      ->check(CLI::Range(10.0, 1000.0));
  app.add_option("--floor-seconds", o.floor_seconds, "Length of the DDS floor run")
      ->check(CLI::Range(0.5, 3600.0));
  app.add_option("--hardware", o.hardware, "Servo bus of robot_server")
      ->check(CLI::IsMember({"sim", "virtual-bus"}));
  handpick::testing::AddProgramsRealtimePriorityFlag(app, o.realtime_priority);
  app.add_flag("--json", o.json, "Print the report as one JSON line");
  app.add_flag("--compare-harvest-log", o.compare_harvest_log,
               "Latency with robot_server's harvest log off and on (--rounds pairs) instead");
  app.add_flag("--compare-camera", o.compare_camera,
               "Latency without and with handpick-camera (test source) and a recorder of its "
               "frames running alongside (--rounds pairs) instead");
  app.add_flag("!--no-recorder", o.camera_recorder,
               "With --compare-camera: the camera without the recorder of its frames");
  app.add_option("--rounds", o.rounds,
                 "With --compare-*: off/on pairs of runs; the ratio is the pairs' median")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
  app.add_flag("--camera-viewer", o.camera_viewer,
               "With --compare-camera: also the live stream to the dashboard's page in headless "
               "Chromium while the camera is on");
  app.add_flag("--keep-cpus-awake", o.keep_cpus_awake,
               "Run beside a spinner in SCHED_IDLE on each CPU, so no CPU halts between the "
               "control path's wake-ups (on a VM a halted virtual CPU can take ms to run again)");
  CLI11_PARSE(app, argc, argv);
  setenv("HANDPICK_SOURCE_DIR", HANDPICK_SOURCE_DIR_DEFAULT, 0);  // the loopback profile
  try {
    std::unique_ptr<handpick::testing::AwakeCpus> awake;
    if (o.keep_cpus_awake) awake = std::make_unique<handpick::testing::AwakeCpus>();
    if (o.compare_harvest_log) return CompareHarvestLog(o);
    if (o.compare_camera) return CompareCamera(o);
    const json summary = RunPipeline(o, handpick::testing::TestDomain(0));
    const json floor = RunFloor(o, handpick::testing::TestDomain(1));
    const Latency pipe = PipelineLatency(summary);
    Report(o, summary, pipe, FloorLatency(floor));
    return pipe.samples > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handpick_system_latency: %s\n", e.what());
    return 1;
  }
}
