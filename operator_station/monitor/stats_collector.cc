#include "operator_station/monitor/stats_collector.h"

#include "shared/dds/text_field.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::monitor {

StatsCollector::StatsCollector(std::size_t capacity_per_series)
    : capacity_per_series_(capacity_per_series) {}

StatsCollector::RobotSeries& StatsCollector::SeriesOf(std::string_view robot_id) {
  auto found = robots_.find(robot_id);
  if (found == robots_.end()) {
    found = robots_.try_emplace(std::string(robot_id), capacity_per_series_).first;
  }
  return found->second;
}

void StatsCollector::Add(const handpick_TargetPose& target) {
  // The sender's monotonic clock: a wall-clock step on the station must not fake a rate.
  SeriesOf(dds::TextOf(target.robot_id))
      .targets.Add(target.send_mono_us != 0 ? target.send_mono_us : target.send_time_us);
}

void StatsCollector::Add(const handpick_JointState& state) {
  RobotSeries& series = SeriesOf(dds::TextOf(state.robot_id));
  series.joint_states.Add(state.mono_us != 0 ? state.mono_us : state.time_us);
  if (const auto latency_ms = series.latency_tracker.Observe(state)) {
    series.latency_ms.Add(*latency_ms);
  }
}

void StatsCollector::Add(const handpick_HarvestEvent& event) {
  if (event.phase != handpick_PHASE_IDLE) return;  // a step of a pick, not the whole pick
  RobotSeries& series = SeriesOf(dds::TextOf(event.robot_id));
  switch (event.outcome) {
    case handpick_OUTCOME_COMPLETED:
      ++series.picks_completed;
      series.pick_duration_ms.Add(static_cast<double>(event.duration_us) / 1000.0);
      break;
    case handpick_OUTCOME_ABORTED:
    case handpick_OUTCOME_INTERRUPTED:  // the robot restarted mid-pick: it did not finish either
      ++series.picks_aborted;
      break;
    case handpick_OUTCOME_TIMEOUT:
      ++series.picks_timed_out;
      break;
    case handpick_OUTCOME_STARTED:
      break;
  }
}

void StatsCollector::Add(const handpick_Fault& fault) {
  if (!fault.active) return;
  ++SeriesOf(dds::TextOf(fault.robot_id))
        .faults_raised[std::string(wire::FaultCodeName(fault.code))];
}

RobotStatsReport StatsCollector::ReportOf(const std::string& robot_id, const RobotSeries& series) {
  RobotStatsReport report;
  report.robot_id = robot_id;
  report.latency_ms = series.latency_ms.Summarize();
  report.latency_dropped = series.latency_ms.dropped();
  report.targets = series.targets.count();
  report.target_rate_hz = series.targets.RateHz();
  report.joint_states = series.joint_states.count();
  report.joint_state_rate_hz = series.joint_states.RateHz();
  report.picks_completed = series.picks_completed;
  report.picks_aborted = series.picks_aborted;
  report.picks_timed_out = series.picks_timed_out;
  report.pick_duration_ms = series.pick_duration_ms.Summarize();
  report.faults_raised = series.faults_raised;
  return report;
}

StatsReport StatsCollector::Report(double seconds) const {
  StatsReport report;
  report.seconds = seconds;
  for (const auto& [robot_id, series] : robots_) {
    report.robots.push_back(ReportOf(robot_id, series));
  }
  return report;
}

}  // namespace handpick::monitor
