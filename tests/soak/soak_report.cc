#include "tests/soak/soak_report.h"

#include <cstdio>

namespace handpick::soak {
namespace {

nlohmann::json SummaryJson(const stats::Summary& s) {
  return {{"count", s.count}, {"p50", s.p50}, {"p99", s.p99}, {"max", s.max}};
}

}  // namespace

double LatencyP99Ms(const PhaseResult& phase) {
  return phase.station_summary.at("latency_ms").at("p99").get<double>();
}

nlohmann::json PhaseJson(const PhaseResult& phase, double nominal_period_us) {
  const auto& rss = phase.robot_rss;
  return {{"robot_rss_kib",
           {{"start", rss.first_kib()},
            {"end", rss.last_kib()},
            {"max", rss.max_kib()},
            {"growth_percent", rss.growth_percent()},
            {"samples", rss.size()}}},
          {"loop",
           {{"nominal_period_us", nominal_period_us},
            {"interval_us", SummaryJson(phase.loop.interval_us)},
            {"deviation_us", SummaryJson(phase.loop.deviation_us)},
            {"joint_states", phase.loop.samples},
            {"seq_gaps", phase.loop.seq_gaps}}},
          {"latency_ms", phase.station_summary.at("latency_ms")},
          {"true_latency_ms", SummaryJson(phase.loop.true_latency_ms)},
          {"targets_sent", phase.station_summary.value("frames", 0)},
          {"monitors_reporting", phase.monitors_reporting}};
}

void PrintPhase(const std::string& title, const PhaseResult& phase, double nominal_period_us) {
  const auto& rss = phase.robot_rss;
  const auto& loop = phase.loop;
  const auto& latency = phase.station_summary.at("latency_ms");
  std::printf("%s\n", title.c_str());
  std::printf(
      "  robot RSS KiB      start %lld  end %lld  max %lld  growth %+.2f %% (%zu samples)\n",
      static_cast<long long>(rss.first_kib()), static_cast<long long>(rss.last_kib()),
      static_cast<long long>(rss.max_kib()), rss.growth_percent(), rss.size());
  std::printf("  loop period us     nominal %.0f  p50 %.0f  p99 %.0f  max %.0f (%zu intervals)\n",
              nominal_period_us, loop.interval_us.p50, loop.interval_us.p99, loop.interval_us.max,
              loop.interval_us.count);
  std::printf(
      "  |period - nominal| p50 %.0f  p99 %.0f  max %.0f us; %llu joint states, %llu gaps\n",
      loop.deviation_us.p50, loop.deviation_us.p99, loop.deviation_us.max,
      static_cast<unsigned long long>(loop.samples),
      static_cast<unsigned long long>(loop.seq_gaps));
  std::printf("  end-to-end ms      p50 %.3f  p99 %.3f  max %.3f (%d samples); targets sent %d\n",
              latency.at("p50").get<double>(), latency.at("p99").get<double>(),
              latency.at("max").get<double>(), latency.at("samples").get<int>(),
              phase.station_summary.value("frames", 0));
  const stats::Summary& truth = phase.loop.true_latency_ms;
  std::printf("  end-to-end, one clock ms  p50 %.3f  p99 %.3f  max %.3f (%zu targets)\n", truth.p50,
              truth.p99, truth.max, truth.count);
}

}  // namespace handpick::soak
