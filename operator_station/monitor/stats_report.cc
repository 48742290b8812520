#include "operator_station/monitor/stats_report.h"

#include <fmt/format.h>

namespace handpick::monitor {
namespace {

nlohmann::json RobotJson(const RobotStatsReport& robot) {
  nlohmann::json faults = nlohmann::json::object();
  for (const auto& [code, count] : robot.faults_raised) faults[code] = count;
  return {{"latency_ms", ToJson(robot.latency_ms)},
          {"latency_dropped", robot.latency_dropped},
          {"targets", robot.targets},
          {"target_rate_hz", robot.target_rate_hz},
          {"joint_states", robot.joint_states},
          {"joint_state_rate_hz", robot.joint_state_rate_hz},
          {"picks",
           {{"completed", robot.picks_completed},
            {"aborted", robot.picks_aborted},
            {"timed_out", robot.picks_timed_out},
            {"duration_ms", ToJson(robot.pick_duration_ms)}}},
          {"faults", faults}};
}

std::string SummaryText(const stats::Summary& s, std::string_view unit, double scale) {
  if (s.count == 0) return "none";
  return fmt::format("n={} p50 {:.1f} p90 {:.1f} p99 {:.1f} max {:.1f} {}", s.count, s.p50 * scale,
                     s.p90 * scale, s.p99 * scale, s.max * scale, unit);
}

std::string FaultsText(const std::map<std::string, std::uint64_t>& faults) {
  if (faults.empty()) return "none";
  std::string text;
  for (const auto& [code, count] : faults) {
    text += fmt::format("{}{} x{}", text.empty() ? "" : ", ", code, count);
  }
  return text;
}

std::string RobotText(const RobotStatsReport& r) {
  return fmt::format(
      "robot {}\n"
      "  latency      {}\n"
      "  targets      {:.1f} Hz ({})\n"
      "  joint states {:.1f} Hz ({})\n"
      "  picks        {} completed, {} aborted, {} timed out; duration {}\n"
      "  faults       {}\n",
      r.robot_id, SummaryText(r.latency_ms, "ms", 1.0), r.target_rate_hz, r.targets,
      r.joint_state_rate_hz, r.joint_states, r.picks_completed, r.picks_aborted, r.picks_timed_out,
      SummaryText(r.pick_duration_ms, "s", 1e-3), FaultsText(r.faults_raised));
}

}  // namespace

nlohmann::json ToJson(const stats::Summary& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"p50", s.p50}, {"p90", s.p90},
          {"p99", s.p99},     {"max", s.max},   {"min", s.min}};
}

nlohmann::json ToJson(const StatsReport& report) {
  nlohmann::json robots = nlohmann::json::object();
  for (const RobotStatsReport& robot : report.robots) robots[robot.robot_id] = RobotJson(robot);
  return {{"seconds", report.seconds}, {"robots", robots}};
}

std::string FormatStatsText(const StatsReport& report) {
  std::string text = fmt::format("over {:.1f} s:\n", report.seconds);
  if (report.robots.empty()) text += "  nothing received\n";
  for (const RobotStatsReport& robot : report.robots) text += RobotText(robot);
  return text;
}

}  // namespace handpick::monitor
