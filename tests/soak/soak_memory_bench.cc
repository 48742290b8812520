// Soak: targets at 1 kHz to a real robot_server for 10 minutes (issue 6, "Load and soak").
// Reports the robot's RSS (start after the warm-up, end, max, growth; pass/fail against 5 %)
// and its control-loop period from JointState time_us (p50/p99/max against the nominal
// period), with the end-to-end latency of the targets. A bench: it reports, it does not fail
// on a figure. Exit 1 only when the run itself broke.
//   handpick_soak [--minutes 10] [--seconds S] [--rate 1000] [--loop-rate 100] [--json]
#include <fmt/format.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "tests/support/dds_test_env.h"
#include "tests/soak/soak_report.h"

namespace {

constexpr double kMaxGrowthPercent = 5;

}  // namespace

int main(int argc, char** argv) {
  using namespace handpick;
  CLI::App app{"handpick soak: 1 kHz targets, robot memory and loop timing", "handpick_soak"};
  soak::PhaseOptions o;
  double minutes = 10;
  double seconds = 0;
  bool json = false;
  app.add_option("--minutes", minutes, "Soak length")->check(CLI::Range(0.05, 1440.0));
  app.add_option("--seconds", seconds, "Soak length in seconds (overrides --minutes)")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--rate", o.target_rate_hz, "Targets per second")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--loop-rate", o.loop_rate_hz, "Robot control loop rate, Hz")
      ->check(CLI::Range(1.0, 2000.0));
  app.add_option("--warmup", o.warmup_s, "Seconds of tracking before counting")
      ->check(CLI::Range(1.0, 600.0));
  app.add_flag("--json", json, "Print one JSON object instead of the table");
  CLI11_PARSE(app, argc, argv);
  signal(SIGPIPE, SIG_IGN);
  soak::UseThisSourceTreeByDefault();
  o.seconds = seconds > 0 ? seconds : minutes * 60;
  o.label = "memory";
  try {
    const soak::PhaseResult phase = soak::RunPhase(testing::TestDomain(0), o);
    const double period_us = 1e6 / o.loop_rate_hz;
    const double growth = phase.robot_rss.growth_percent();
    const bool pass = growth <= kMaxGrowthPercent;
    if (json) {
      nlohmann::json report = soak::PhaseJson(phase, period_us);
      report["seconds"] = o.seconds;
      report["target_rate_hz"] = o.target_rate_hz;
      report["rss_within_5_percent"] = pass;
      std::printf("%s\n", report.dump().c_str());
      return 0;
    }
    soak::PrintPhase(fmt::format("soak: {:.0f} s of targets at {:.0f} Hz, robot loop {:.0f} Hz",
                                 o.seconds, o.target_rate_hz, o.loop_rate_hz),
                     phase, period_us);
    std::printf("robot RSS growth %+.2f %% (limit %.0f %%): %s\n", growth, kMaxGrowthPercent,
                pass ? "PASS" : "FAIL");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handpick_soak: %s\n", e.what());
    return 1;
  }
}
