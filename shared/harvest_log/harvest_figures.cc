#include "shared/harvest_log/harvest_figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "shared/stats/sample_stats.h"

namespace handpick::harvest_log {
namespace {

constexpr std::int64_t kHourUs = 3'600'000'000;
constexpr const char* kPhaseNames[kPhaseCount] = {"grip",      "cut",     "twist", "retreat",
                                                  "to basket", "release", "return"};
constexpr const char* kServoNames[kServoCount] = {"waist",       "shoulder",    "elbow",
                                                  "wrist pitch", "wrist twist", "gripper"};
// Histograms have about this many bins (round widths, as chart ticks are) up to the 99th
// percentile; the last bin holds the rest.
constexpr double kHistogramBins = 30;

bool Completed(const PickRow& pick) { return View(pick.outcome) == "OUTCOME_COMPLETED"; }

double Seconds(std::int64_t us) { return static_cast<double>(us) / 1e6; }

Summary Summarise(std::vector<double> values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.median = stats::Percentile(values, 50);
  s.p10 = stats::Percentile(values, 10);
  s.p90 = stats::Percentile(values, 90);
  return s;
}

Histogram MakeHistogram(const std::vector<double>& values) {
  Histogram h;
  if (values.empty()) return h;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  h.bin_s = stats::NiceStep(stats::Percentile(sorted, 99) / kHistogramBins);
  const auto bins =
      static_cast<std::size_t>(std::floor(stats::Percentile(sorted, 99) / h.bin_s)) + 2;
  h.counts.assign(bins, 0);
  for (double v : values) {
    const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor(v / h.bin_s)));
    ++h.counts[std::min(bin, bins - 1)];
  }
  return h;
}

std::int64_t HourOf(std::int64_t us) { return us >= 0 ? us / kHourUs * kHourUs : us; }

void CountOutcomes(const std::vector<PickRow>& picks, HarvestFigures& f) {
  std::map<std::pair<std::string, std::string>, std::uint32_t> reasons;
  std::set<std::string> robots;
  std::set<std::string> operators;
  f.first_us = picks.empty() ? 0 : picks.front().start_us;
  for (const PickRow& p : picks) {
    robots.emplace(View(p.robot_id));
    if (!View(p.operator_name).empty()) operators.emplace(View(p.operator_name));
    f.first_us = std::min(f.first_us, p.start_us);
    f.last_us = std::max(f.last_us, p.end_us);
    ++f.picks;
    if (Completed(p)) {
      ++f.completed;
    } else {
      ++f.failed;
      ++reasons[{std::string(View(p.outcome)), std::string(View(p.reason))}];
    }
  }
  f.robots.assign(robots.begin(), robots.end());
  f.operators.assign(operators.begin(), operators.end());
  f.success_rate = f.picks > 0 ? static_cast<double>(f.completed) / f.picks : 0;
  for (const auto& [key, count] : reasons)
    f.failure_reasons.push_back({key.first, key.second, count});
  std::stable_sort(f.failure_reasons.begin(), f.failure_reasons.end(),
                   [](const ReasonCount& a, const ReasonCount& b) { return a.picks > b.picks; });
}

void CountPerHour(const std::vector<PickRow>& picks, HarvestFigures& f) {
  if (picks.empty()) return;
  const std::int64_t first =
      HourOf(std::min_element(picks.begin(), picks.end(), [](auto& a, auto& b) {
               return a.end_us < b.end_us;
             })->end_us);
  const std::int64_t last = HourOf(f.last_us);
  for (std::int64_t hour = first; hour <= last; hour += kHourUs) f.per_hour.push_back({hour, 0, 0});
  for (const PickRow& p : picks) {
    HourCount& bucket = f.per_hour[static_cast<std::size_t>((HourOf(p.end_us) - first) / kHourUs)];
    ++(Completed(p) ? bucket.completed : bucket.failed);
  }
}

// Each pick of a session after its first one: the time since the previous pick ended is the
// operator's targeting (a break when longer than kBreakSeconds). The first pick's targeting is
// unknown: the log's session starts at its first event.
void TimeFruits(const std::vector<PickRow>& picks, HarvestFigures& f) {
  std::vector<const PickRow*> ordered;
  for (const PickRow& p : picks) ordered.push_back(&p);
  std::stable_sort(ordered.begin(), ordered.end(), [](const PickRow* a, const PickRow* b) {
    return std::make_tuple(View(a->robot_id), a->session_id, a->start_us) <
           std::make_tuple(View(b->robot_id), b->session_id, b->start_us);
  });
  std::vector<double> automatic;
  std::vector<double> targeting;
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    const PickRow& p = *ordered[i];
    if (!Completed(p)) continue;
    FruitTime t{.end_us = p.end_us, .automatic_s = Seconds(p.end_us - p.start_us)};
    const PickRow* previous = i > 0 ? ordered[i - 1] : nullptr;
    if (previous != nullptr && View(previous->robot_id) == View(p.robot_id) &&
        previous->session_id == p.session_id) {
      const double gap = Seconds(p.start_us - previous->end_us);
      t.operator_known = gap >= 0 && gap <= kBreakSeconds;
      t.operator_s = t.operator_known ? gap : 0;
    }
    automatic.push_back(t.automatic_s);
    if (t.operator_known) targeting.push_back(t.operator_s);
    f.fruit_times.push_back(t);
  }
  std::stable_sort(f.fruit_times.begin(), f.fruit_times.end(),
                   [](const FruitTime& a, const FruitTime& b) { return a.end_us < b.end_us; });
  f.automatic_s = Summarise(automatic);
  f.operator_s = Summarise(targeting);
  f.automatic_histogram = MakeHistogram(automatic);
  f.operator_histogram = MakeHistogram(targeting);
}

void TimePhases(const std::vector<PickRow>& picks, HarvestFigures& f) {
  for (std::size_t phase = 0; phase < kPhaseCount; ++phase) {
    std::vector<double> ms;
    for (const PickRow& p : picks) {
      if (Completed(p)) ms.push_back(p.phase_ms[phase]);
    }
    f.phases.push_back({kPhaseNames[phase], Summarise(std::move(ms))});
  }
}

void PlacePicks(const std::vector<PickRow>& picks, HarvestFigures& f) {
  for (const PickRow& p : picks) {
    if (p.target_known) {
      f.positions.push_back({p.target_m, Completed(p)});
    } else {
      ++f.picks_without_target;
    }
  }
}

void TraceServos(const std::vector<PickRow>& picks, HarvestFigures& f) {
  std::vector<const PickRow*> ordered;
  for (const PickRow& p : picks) {
    const bool measured = std::any_of(p.peak_temperature_c.begin(), p.peak_temperature_c.end(),
                                      [](double c) { return c > 0; });
    if (measured) ordered.push_back(&p);
  }
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const PickRow* a, const PickRow* b) { return a->end_us < b->end_us; });
  for (std::size_t servo = 0; servo < kServoCount; ++servo) {
    ServoTrace& trace = f.servos.emplace_back();
    trace.name = kServoNames[servo];
    for (const PickRow* p : ordered) {
      trace.end_us.push_back(p->end_us);
      trace.peak_temperature_c.push_back(p->peak_temperature_c[servo]);
      trace.peak_load.push_back(p->peak_load[servo]);
    }
  }
}

void TotalSessions(const std::vector<SessionRow>& sessions, HarvestFigures& f) {
  SessionTotals& t = f.sessions;
  t.sessions = sessions.size();
  for (const SessionRow& s : sessions) {
    t.tracking_s += s.tracking_s;
    t.picking_s += s.picking_s;
    t.targets_rejected += s.targets_rejected;
    t.targets_late += s.targets_late;
    t.longest_link_gap_ms = std::max(t.longest_link_gap_ms, s.longest_link_gap_ms);
  }
}

void CountFaults(const std::vector<FaultRow>& faults, HarvestFigures& f) {
  std::map<std::string, std::uint32_t> raised;
  for (const FaultRow& fault : faults) {
    if (fault.active) ++raised[std::string(View(fault.code))];
  }
  for (const auto& [code, count] : raised) f.faults.push_back({code, count});
  std::stable_sort(f.faults.begin(), f.faults.end(),
                   [](const FaultCount& a, const FaultCount& b) { return a.raised > b.raised; });
}

}  // namespace

const char* ServoName(std::size_t servo) { return servo < kServoCount ? kServoNames[servo] : ""; }

HarvestFigures ComputeFigures(const std::vector<PickRow>& picks,
                              const std::vector<SessionRow>& sessions,
                              const std::vector<FaultRow>& faults) {
  HarvestFigures f;
  CountOutcomes(picks, f);
  CountPerHour(picks, f);
  TimeFruits(picks, f);
  TimePhases(picks, f);
  PlacePicks(picks, f);
  TraceServos(picks, f);
  TotalSessions(sessions, f);
  CountFaults(faults, f);
  return f;
}

}  // namespace handpick::harvest_log
