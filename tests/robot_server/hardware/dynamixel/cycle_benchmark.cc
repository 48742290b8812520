// One control cycle (SYNC WRITE of goals + reading the 4 servos' states) of the real serial
// driver against the virtual bus over a pty at 1 Mbit/s. The virtual bus paces every frame at
// its wire time and honours the return delay, so the cycle's floor is the wire time of its
// frames plus the return delays; the benchmark reports measured / that floor (same run).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "robot_server/hardware/dynamixel/dynamixel_joint_bus.h"
#include "robot_server/tools/virtual_bus/virtual_bus_server.h"
#include "tests/robot_server/hardware/dynamixel/bus_test_support.h"

namespace handpick::hardware::dynamixel {
namespace {

void RunCycles(benchmark::State& state, const char* spec, const char* elbow_model) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dxl_bench_" + std::to_string(::getpid()) + "_" + elbow_model);
  std::filesystem::create_directories(dir);
  VirtualBusOptions options;
  options.link_path = (dir / "tty").string();
  options.servos = ParseServoSpec(spec);
  VirtualBusServer server(options);
  server.Start();
  config::ServoBusConfig config = testing::TestBusConfig(options.link_path, elbow_model);
  auto bus = DynamixelJointBus::Create(config);
  if (bus->Configure() != BusStatus::kOk || bus->SetTorque(true) != BusStatus::kOk) {
    state.SkipWithError("bring-up on the virtual bus failed");
    return;
  }
  JointGoals goals{};
  JointFeedbacks feedback;
  double wire_us = 0, measured_us = 0;
  std::int64_t failures = 0;
  for (auto _ : state) {
    bus->ResetWireTime();
    const auto start = std::chrono::steady_clock::now();
    failures += bus->WriteGoals(goals) != BusStatus::kOk;
    failures += bus->ReadStates(&feedback) != BusStatus::kOk;
    measured_us +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    wire_us += bus->wire_time_us();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["wire_plus_delay_us"] = wire_us / n;
  state.counters["measured_us"] = measured_us / n;
  state.counters["ratio"] = measured_us / wire_us;
  state.counters["failures"] = static_cast<double>(failures);
  bus.reset();
  server.Stop();
  std::filesystem::remove_all(dir);
}

void BM_CycleSeedArm(benchmark::State& state) {
  RunCycles(state, "1:mx28-p1,2:mx28-p1,3:mx28-p1,4:ax12a", "mx28-p1");
}
void BM_CycleMixedChain(benchmark::State& state) {
  RunCycles(state, "1:mx28-p1,2:mx28-p1,3:mx28-p2,4:ax12a", "mx28-p2");
}
BENCHMARK(BM_CycleSeedArm)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CycleMixedChain)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace handpick::hardware::dynamixel

BENCHMARK_MAIN();
