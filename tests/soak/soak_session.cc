#include "tests/soak/soak_session.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

#include "tests/support/system_launch.h"

namespace handpick::soak {
namespace {

using namespace std::chrono_literals;
using system_testing::ChildProcess;

// JointState faster than the loop so every periodic cycle publishes one (the robot node
// schedules the next JointState one period after the current cycle, so an equal rate skips).
std::string RobotConfig(const PhaseOptions& o) {
  return fmt::format(
      "control {{ loop_rate_hz: {} joint_state_rate_hz: 1000 status_rate_hz: 10 }}\n",
      o.loop_rate_hz);
}

// The scripted operator at the target rate with a harvest gesture it never makes (pinch), so
// the arm tracks the whole time.
std::string StationConfig(const PhaseOptions& o) {
  return fmt::format(
      "hand {{ source {{ scripted {{ frame_rate_hz: {} hand_loss_probability: 0 }} }}\n"
      "       gestures {{ harvest_gesture: PINCH }} }}\n",
      o.target_rate_hz);
}

std::vector<std::unique_ptr<ChildProcess>> StartMonitors(std::uint32_t domain, int count,
                                                         double seconds) {
  std::vector<std::unique_ptr<ChildProcess>> monitors;
  for (int i = 0; i < count; ++i) {
    monitors.push_back(system_testing::StartMonitor(
        domain, {"stats", "--seconds", fmt::format("{}", seconds), "--json"}));
  }
  return monitors;
}

// Monitors whose stats report (robots.<id>.joint_states) saw `robot_id`'s joint states.
int MonitorsReporting(std::vector<std::unique_ptr<ChildProcess>>& monitors,
                      const std::string& robot_id) {
  int reporting = 0;
  for (auto& monitor : monitors) {
    const auto report = system_testing::ReadJsonLine(*monitor, 30s);
    const auto robots =
        report ? report->value("robots", nlohmann::json::object()) : nlohmann::json::object();
    if (robots.contains(robot_id) && robots[robot_id].value("joint_states", 0) > 0) ++reporting;
    system_testing::Stop(*monitor, 5s);
  }
  return reporting;
}

// Samples RSS once a second while the station runs; resets the loop meter after the warm-up.
void Watch(ChildProcess& robot, LoopJitterMeter& meter, const PhaseOptions& o,
           PhaseResult* result) {
  const auto start = std::chrono::steady_clock::now();
  const auto warm = start + std::chrono::duration<double>(o.warmup_s);
  const auto end = warm + std::chrono::duration<double>(o.seconds);
  bool counting = false;
  for (auto next = start; std::chrono::steady_clock::now() < end; next += 1s) {
    std::this_thread::sleep_until(next);
    if (!counting && std::chrono::steady_clock::now() >= warm) {
      meter.Reset();
      counting = true;
    }
    if (counting && !result->robot_rss.Sample(robot.pid())) {
      throw std::runtime_error("robot_server exited during the soak: " + robot.output());
    }
    const auto elapsed = std::chrono::duration<double>(next - warm).count();
    if (o.progress && counting && static_cast<int>(elapsed) % 60 == 0 && elapsed > 0) {
      std::fprintf(stderr, "%s: %.0f of %.0f s, robot RSS %lld KiB\n", o.label.c_str(), elapsed,
                   o.seconds, static_cast<long long>(result->robot_rss.last_kib()));
    }
  }
}

}  // namespace

void UseThisSourceTreeByDefault() { setenv("HANDPICK_SOURCE_DIR", HANDPICK_SOURCE_DIR_DEFAULT, 0); }

PhaseResult RunPhase(std::uint32_t domain, const PhaseOptions& o) {
  const std::string robot_id = "soak-" + o.label;
  const auto robot_config =
      system_testing::WriteTestFile("soak-robot-" + o.label + ".pbtxt", RobotConfig(o));
  const auto station_config =
      system_testing::WriteTestFile("soak-station-" + o.label + ".pbtxt", StationConfig(o));
  PhaseResult result;
  LoopJitterMeter meter(domain, robot_id, 1e6 / o.loop_rate_hz);
  const std::string priority = std::to_string(o.realtime_priority);
  auto robot = system_testing::StartRobot(
      domain, robot_id, {"--config", robot_config.string(), "--realtime-priority", priority});
  const double total_s = o.warmup_s + o.seconds;
  auto monitors = StartMonitors(domain, o.monitors, total_s);
  const int fruits = static_cast<int>(std::min(1000.0, total_s + 5));  // more than it visits
  // The station's own allowance: its auto-start waits for the robot before streaming.
  auto station = system_testing::StartStation(
      domain, robot_id,
      {"--config", station_config.string(), "--fruits", std::to_string(fruits), "--auto-start",
       "--json", "--duration", fmt::format("{}", total_s + 5), "--realtime-priority", priority});
  Watch(*robot, meter, o, &result);
  result.loop = meter.Summary();
  const auto summary = system_testing::ReadJsonLine(*station, 60s);
  if (!summary)
    throw std::runtime_error("operator_station printed no summary: " + station->output());
  result.station_summary = *summary;
  station->WaitForExit(10s);
  result.monitors_reporting = MonitorsReporting(monitors, robot_id);
  system_testing::Stop(*robot, 15s);
  return result;
}

}  // namespace handpick::soak
