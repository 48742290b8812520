// Accumulates the samples of a stats window per robot (targets, joint states, picks,
// faults) and summarises them into a StatsReport. Pure: the caller feeds samples and says
// how long the window was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "operator_station/monitor/rate_meter.h"
#include "operator_station/monitor/stats_report.h"
#include "operator_station/monitor/target_latency_tracker.h"
#include "shared/stats/sample_stats.h"

namespace handpick::monitor {

class StatsCollector {
 public:
  // `capacity_per_series`: values kept per latency/duration series and robot (storage is
  // reserved when a robot is first seen); later values are counted as dropped.
  explicit StatsCollector(std::size_t capacity_per_series);

  void Add(const handpick_TargetPose& target);
  void Add(const handpick_JointState& state);
  // Counts whole picks (phase PHASE_IDLE): completed with their duration, aborted, timed out.
  void Add(const handpick_HarvestEvent& event);
  // Counts raised faults (active) by code; clears are not counted.
  void Add(const handpick_Fault& fault);

  // The report of a window of `seconds`; rates come from the samples' timestamps (RateMeter).
  StatsReport Report(double seconds) const;

 private:
  struct RobotSeries {
    explicit RobotSeries(std::size_t capacity) : latency_ms(capacity), pick_duration_ms(capacity) {}
    TargetLatencyTracker latency_tracker;
    stats::SampleStats latency_ms;
    stats::SampleStats pick_duration_ms;
    RateMeter targets;       // by TargetPose.send_time_us
    RateMeter joint_states;  // by JointState.time_us
    std::uint64_t picks_completed = 0;
    std::uint64_t picks_aborted = 0;
    std::uint64_t picks_timed_out = 0;
    std::map<std::string, std::uint64_t> faults_raised;
  };

  RobotSeries& SeriesOf(std::string_view robot_id);
  static RobotStatsReport ReportOf(const std::string& robot_id, const RobotSeries& series);

  std::size_t capacity_per_series_;
  std::map<std::string, RobotSeries, std::less<>> robots_;
};

}  // namespace handpick::monitor
