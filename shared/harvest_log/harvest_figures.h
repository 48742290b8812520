// The figures a grower asks of a harvest log, computed from its rows: picks per hour, success
// and failure reasons, time per fruit split into the operator's targeting and the automatic
// pick (the seed's two measures), phase durations, where the picks were, and how hot and loaded
// the servos ran. Pure: rows in, numbers out; the page, JSON and CSV are drawn from these.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/harvest_log/harvest_log_rows.h"

namespace handpick::harvest_log {

// Time since the previous pick (or the session's start) longer than this is a break, not
// targeting: it is left out of the operator's time.
inline constexpr double kBreakSeconds = 300;

struct HourCount {
  std::int64_t hour_start_us = 0;  // UTC hour boundary
  std::uint32_t completed = 0;
  std::uint32_t failed = 0;
};

struct ReasonCount {
  std::string outcome;  // "OUTCOME_ABORTED" ...
  std::string reason;
  std::uint32_t picks = 0;
};

// One completed pick's time: what the operator spent reaching it and what the robot spent
// picking it.
struct FruitTime {
  std::int64_t end_us = 0;
  double automatic_s = 0;
  bool operator_known = false;  // false: the first pick of an unknown session, or after a break
  double operator_s = 0;
};

struct Histogram {
  double bin_s = 0;                   // every bin's width, from 0
  std::vector<std::uint32_t> counts;  // counts[i]: [i·bin_s, (i+1)·bin_s); the last holds the rest
};

// Nearest-rank percentiles, as shared/stats computes them (its Summary has no 10th).
struct Summary {
  std::size_t count = 0;
  double mean = 0;
  double median = 0;
  double p10 = 0;
  double p90 = 0;
};

struct PhaseFigures {
  std::string name;  // "grip", "cut" ...
  Summary ms;        // over completed picks
};

struct PickPoint {
  std::array<double, 3> target_m{};
  bool completed = false;
};

// One servo's peaks pick by pick, in time order.
struct ServoTrace {
  std::string name;  // "waist" ... "gripper"
  std::vector<std::int64_t> end_us;
  std::vector<double> peak_temperature_c;
  std::vector<double> peak_load;
};

struct SessionTotals {
  std::size_t sessions = 0;
  double tracking_s = 0;
  double picking_s = 0;
  std::uint64_t targets_rejected = 0;
  std::uint64_t targets_late = 0;
  double longest_link_gap_ms = 0;
};

struct FaultCount {
  std::string code;
  std::uint32_t raised = 0;
};

struct HarvestFigures {
  std::int64_t first_us = 0;  // the earliest pick start, 0 without picks
  std::int64_t last_us = 0;   // the latest pick end
  std::vector<std::string> robots;
  std::vector<std::string> operators;  // named on the picks (station configs' operator_name)
  std::uint32_t picks = 0;
  std::uint32_t completed = 0;
  std::uint32_t failed = 0;
  double success_rate = 0;                   // completed / picks, 0 without picks
  std::vector<ReasonCount> failure_reasons;  // most frequent first
  std::vector<HourCount> per_hour;           // every hour from the first to the last, gaps as 0
  std::vector<FruitTime> fruit_times;        // completed picks, by end time
  Summary automatic_s;
  Summary operator_s;
  Histogram automatic_histogram;
  Histogram operator_histogram;
  std::vector<PhaseFigures> phases;
  std::vector<PickPoint> positions;  // the picks with a known target
  std::uint32_t picks_without_target = 0;
  std::vector<ServoTrace> servos;
  SessionTotals sessions;
  std::vector<FaultCount> faults;  // raised, most frequent first
};

// The servo names of a pick row's peaks, in kServoCount order.
const char* ServoName(std::size_t servo);

HarvestFigures ComputeFigures(const std::vector<PickRow>& picks,
                              const std::vector<SessionRow>& sessions,
                              const std::vector<FaultRow>& faults);

}  // namespace handpick::harvest_log
