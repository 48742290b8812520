// The latency floor of the transport: a bare TargetPose writer process -> reader process at a
// fixed rate with the target QoS, one-way latency from the sample's send_time_us (both
// processes on this machine share the clock). Baseline in the same run: the same rate of
// timestamps through a plain pipe between two processes (the OS wake-up floor), so the
// report says what DDS adds. The system's end-to-end latency is compared against this later.
//   handpick_dds_latency_floor [--rate 120] [--seconds 10] [--json]
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "shared/dds/dds_flags.h"
#include "shared/dds/reader.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/support/child_process.h"

namespace {

using namespace handpick;
using namespace std::chrono_literals;

struct BenchFlags {
  dds::DdsFlags dds;
  double rate_hz = 120;
  double seconds = 10;
  bool json = false;
  std::string role = "run";  // run | dds-writer | pipe-writer (the last two are child roles)
  std::string self;
};

struct LatencyStats {
  std::size_t received = 0;
  std::size_t expected = 0;
  std::uint64_t first_seq = 0;  // > 1: samples were written before the reader matched
  double p50_us = 0, p99_us = 0, max_us = 0;
};

LatencyStats Summarise(std::vector<double> latencies_us, std::size_t expected) {
  LatencyStats s;
  s.received = latencies_us.size();
  s.expected = expected;
  if (latencies_us.empty()) return s;
  std::sort(latencies_us.begin(), latencies_us.end());
  auto at = [&](double q) {
    return latencies_us[std::min(latencies_us.size() - 1,
                                 static_cast<std::size_t>(q * latencies_us.size()))];
  };
  s.p50_us = at(0.50);
  s.p99_us = at(0.99);
  s.max_us = latencies_us.back();
  return s;
}

// Calls `emit(i)` at `rate_hz` for `seconds`, on steady-clock ticks (no drift).
template <class Emit>
void AtRate(double rate_hz, double seconds, Emit emit) {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
  const auto count = static_cast<std::uint64_t>(rate_hz * seconds);
  auto next = std::chrono::steady_clock::now();
  for (std::uint64_t i = 1; i <= count; ++i) {
    std::this_thread::sleep_until(next);
    emit(i);
    next += period;
  }
}

int RunDdsWriter(const BenchFlags& flags) {
  const dds::Participant participant = dds::MakeParticipant(flags.dds);
  dds::Writer<handpick_TargetPose> writer(participant);
  if (!writer.WaitForMatched(1, 30s)) return 1;
  std::this_thread::sleep_for(200ms);  // let the reader's side of discovery settle too
  auto pose = dds::MakeSample<handpick_TargetPose>(flags.dds.robot_id);
  std::size_t failed_writes = 0;
  AtRate(flags.rate_hz, flags.seconds, [&](std::uint64_t i) {
    pose.seq = i;
    pose.send_time_us = dds::WallClockMicros();
    if (!writer.Write(pose)) ++failed_writes;
  });
  if (failed_writes > 0) std::fprintf(stderr, "%zu writes failed\n", failed_writes);
  std::printf("done\n");
  std::fflush(stdout);
  return 0;
}

int RunPipeWriter(const BenchFlags& flags) {
  AtRate(flags.rate_hz, flags.seconds, [](std::uint64_t) {
    std::printf("%lld\n", static_cast<long long>(dds::WallClockMicros()));
    std::fflush(stdout);
  });
  std::printf("done\n");
  std::fflush(stdout);
  return 0;
}

std::vector<std::string> ChildArgs(const BenchFlags& flags, const char* role) {
  std::vector<std::string> args{"--role",     role,
                                "--rate",     fmt::format("{}", flags.rate_hz),
                                "--seconds",  fmt::format("{}", flags.seconds),
                                "--domain",   std::to_string(flags.dds.domain_id),
                                "--robot-id", flags.dds.robot_id};
  if (!flags.dds.profile.empty()) args.insert(args.end(), {"--dds-profile", flags.dds.profile});
  return args;
}

std::size_t Expected(const BenchFlags& flags) {
  return static_cast<std::size_t>(flags.rate_hz * flags.seconds);
}

LatencyStats MeasurePipe(const BenchFlags& flags) {
  testing::ChildProcess child(flags.self, ChildArgs(flags, "pipe-writer"));
  std::vector<double> latencies;
  latencies.reserve(Expected(flags));
  while (auto line = child.ReadLine(5s)) {
    if (*line == "done") break;
    latencies.push_back(static_cast<double>(dds::WallClockMicros() - std::stoll(*line)));
  }
  child.WaitForExit(5s);
  return Summarise(std::move(latencies), Expected(flags));
}

LatencyStats MeasureDds(const BenchFlags& flags) {
  const dds::Participant participant = dds::MakeParticipant(flags.dds);
  dds::Reader<handpick_TargetPose> reader(participant, {.robot_id = flags.dds.robot_id});
  dds::WaitSet waitset(participant);
  waitset.AttachData(reader.handle(), 1);
  testing::ChildProcess writer(flags.self, ChildArgs(flags, "dds-writer"));
  std::vector<double> latencies;
  latencies.reserve(Expected(flags));
  const auto limit =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(flags.seconds) + 40s;
  std::uint64_t first_seq = 0;
  auto take = [&] {
    const auto taken = reader.Take();
    const std::int64_t now_us = dds::WallClockMicros();
    if (!taken.ok()) return;
    for (const auto& pose : taken->samples) {
      if (first_seq == 0) first_seq = pose.seq;
      latencies.push_back(static_cast<double>(now_us - pose.send_time_us));
    }
  };
  while (!writer.WaitForExit(0ms) && std::chrono::steady_clock::now() < limit) {
    if (!waitset.Wait(50ms).ok()) break;
    take();
  }
  take();  // what arrived just before the writer exited
  LatencyStats stats = Summarise(std::move(latencies), Expected(flags));
  stats.first_seq = first_seq;
  return stats;
}

nlohmann::json ToJson(const LatencyStats& s) {
  return {{"received", s.received},
          {"expected", s.expected},
          {"p50_us", s.p50_us},
          {"p99_us", s.p99_us},
          {"max_us", s.max_us}};
}

void Report(const BenchFlags& flags, const LatencyStats& dds_stats, const LatencyStats& pipe) {
  const double ratio = pipe.p50_us > 0 ? dds_stats.p50_us / pipe.p50_us : 0;
  if (flags.json) {
    const nlohmann::json report = {{"rate_hz", flags.rate_hz},
                                   {"seconds", flags.seconds},
                                   {"dds_target_pose", ToJson(dds_stats)},
                                   {"pipe_baseline", ToJson(pipe)},
                                   {"p50_ratio_dds_over_pipe", ratio}};
    std::printf("%s\n", report.dump(2).c_str());
    return;
  }
  auto line = [](const char* name, const LatencyStats& s) {
    std::printf("%-16s %6zu/%-6zu p50 %8.1f us  p99 %8.1f us  max %8.1f us\n", name, s.received,
                s.expected, s.p50_us, s.p99_us, s.max_us);
  };
  std::printf("latency floor at %.0f Hz for %.1f s (one way, two processes)\n", flags.rate_hz,
              flags.seconds);
  line("dds TargetPose", dds_stats);
  line("pipe baseline", pipe);
  std::printf("p50 ratio dds/pipe: %.2f\n", ratio);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("handpick DDS latency floor: TargetPose writer -> reader across two processes");
  BenchFlags flags;
  flags.self = "/proc/self/exe";
  dds::AddDdsFlags(app, flags.dds);
  app.add_option("--rate", flags.rate_hz, "samples per second")->check(CLI::Range(1.0, 5000.0));
  app.add_option("--seconds", flags.seconds, "duration")->check(CLI::Range(0.1, 3600.0));
  app.add_flag("--json", flags.json, "print the report as JSON");
  app.add_option("--role", flags.role, "internal: child role")
      ->check(CLI::IsMember({"run", "dds-writer", "pipe-writer"}));
  CLI11_PARSE(app, argc, argv);
  try {
    flags.self = std::filesystem::read_symlink("/proc/self/exe").string();
    if (flags.role == "dds-writer") return RunDdsWriter(flags);
    if (flags.role == "pipe-writer") return RunPipeWriter(flags);
    const LatencyStats pipe = MeasurePipe(flags);
    const LatencyStats dds_stats = MeasureDds(flags);
    Report(flags, dds_stats, pipe);
    return dds_stats.received > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handpick_dds_latency_floor: %s\n", e.what());
    return 1;
  }
}
