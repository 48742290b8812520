// Load: 20 handpick-monitor processes subscribed at once against none, in the same run
// (issue 6, "Load and soak"). Two phases on fresh processes, same settings: the robot's
// control-loop period p99 and the end-to-end latency p99 (hand frame captured -> goal written,
// as in handpick_system_latency) with the monitors over without; targets x1.10 and x1.20.
// Reports; exit 1 only when the run itself broke.
//   handpick_soak_monitors [--seconds 60] [--monitors 20] [--rate 120] [--dds-profile NAME]
//                          [--realtime-priority 40] [--json]
#include <fmt/format.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "shared/app/thread_priority.h"
#include "tests/soak/soak_report.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/realtime_class.h"

namespace {

// Issue 20: the loop's timing unchanged (within noise), the end-to-end p99 at most 20 % up.
constexpr double kMaxLoopRatio = 1.10;
constexpr double kMaxLatencyRatio = 1.20;

double Ratio(double loaded, double baseline) { return baseline > 0 ? loaded / baseline : 0; }

}  // namespace

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App app{"handpick load: N monitors subscribed vs none", "handpick_soak_monitors"};
  soak::PhaseOptions o;
  o.target_rate_hz = 120;
  o.warmup_s = 5;
  int monitors = 20;
  bool json = false;
  o.realtime_priority = app::kServiceRealtimePriority;
  app.add_option("--seconds", o.seconds, "Measured seconds per phase")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--monitors", monitors, "Monitors in the loaded phase")->check(CLI::Range(1, 100));
  app.add_option("--rate", o.target_rate_hz, "Targets per second")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--loop-rate", o.loop_rate_hz, "Robot control loop rate, Hz")
      ->check(CLI::Range(1.0, 2000.0));
  app.add_option("--warmup", o.warmup_s, "Seconds before counting")->check(CLI::Range(1.0, 600.0));
  std::string profile = "loopback";
  app.add_option("--dds-profile", profile,
                 "DDS profile of every program, a file of deploy/dds without .xml "
                 "(wifi-unicast: the Wi-Fi profile on this machine)");
  testing::AddProgramsRealtimePriorityFlag(app, o.realtime_priority);
  app.add_flag("--json", json, "Print one JSON object instead of the table");
  CLI11_PARSE(app, argc, argv);
  signal(SIGPIPE, SIG_IGN);
  soak::UseThisSourceTreeByDefault();
  setenv("HANDPICK_TEST_DDS_PROFILE", profile.c_str(), 1);
  o.progress = false;
  try {
    o.label = "baseline";
    const soak::PhaseResult baseline = soak::RunPhase(testing::TestDomain(0), o);
    o.label = "monitors";
    o.monitors = monitors;
    const soak::PhaseResult loaded = soak::RunPhase(testing::TestDomain(1), o);
    const double period_us = 1e6 / o.loop_rate_hz;
    const double loop_ratio = Ratio(loaded.loop.interval_us.p99, baseline.loop.interval_us.p99);
    const double latency_ratio = Ratio(soak::LatencyP99Ms(loaded), soak::LatencyP99Ms(baseline));
    // The robot's figure rests on its clock-offset estimate, which the monitors' traffic can
    // skew (the station's joint states queue behind theirs); the one-clock figure cannot be.
    const double true_ratio =
        Ratio(loaded.loop.true_latency_ms.p99, baseline.loop.true_latency_ms.p99);
    const bool met = loop_ratio <= kMaxLoopRatio && latency_ratio <= kMaxLatencyRatio &&
                     loaded.monitors_reporting == monitors;
    if (json) {
      const nlohmann::json report = {{"seconds", o.seconds},
                                     {"monitors", monitors},
                                     {"realtime_priority", o.realtime_priority},
                                     {"baseline", soak::PhaseJson(baseline, period_us)},
                                     {"loaded", soak::PhaseJson(loaded, period_us)},
                                     {"loop_period_p99_ratio", loop_ratio},
                                     {"latency_p99_ratio", latency_ratio},
                                     {"true_latency_p99_ratio", true_ratio},
                                     {"target_met", met}};
      std::printf("%s\n", report.dump().c_str());
      return 0;
    }
    std::printf("robot_server and operator_station at --realtime-priority %d%s\n",
                o.realtime_priority, o.realtime_priority > 0 ? " (SCHED_FIFO)" : " (ordinary)");
    soak::PrintPhase(
        fmt::format("no monitors, {:.0f} s at {:.0f} targets/s", o.seconds, o.target_rate_hz),
        baseline, period_us);
    soak::PrintPhase(fmt::format("{} monitors subscribed ({} reported joint states)", monitors,
                                 loaded.monitors_reporting),
                     loaded, period_us);
    std::printf(
        "with/without: loop period p99 x%.3f (target <= %.2f), end-to-end p99 x%.3f (target <= "
        "%.2f): %s\n",
        loop_ratio, kMaxLoopRatio, latency_ratio, kMaxLatencyRatio, met ? "met" : "NOT met");
    std::printf("with/without: end-to-end p99 on one clock x%.3f\n", true_ratio);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handpick_soak_monitors: %s\n", e.what());
    return 1;
  }
}
