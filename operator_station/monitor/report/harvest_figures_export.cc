#include "operator_station/monitor/report/harvest_figures_export.h"

#include <fmt/format.h>

namespace handpick::report {
namespace {

nlohmann::json ToJson(const harvest_log::Summary& s) {
  return {
      {"count", s.count}, {"mean", s.mean}, {"median", s.median}, {"p10", s.p10}, {"p90", s.p90}};
}

nlohmann::json ToJson(const harvest_log::Histogram& h) {
  return {{"bin_s", h.bin_s}, {"counts", h.counts}};
}

nlohmann::json PerHourJson(const harvest_log::HarvestFigures& f) {
  nlohmann::json hours = nlohmann::json::array();
  for (const harvest_log::HourCount& h : f.per_hour) {
    hours.push_back(
        {{"hour_start_us", h.hour_start_us}, {"completed", h.completed}, {"failed", h.failed}});
  }
  return hours;
}

nlohmann::json FruitTimesJson(const harvest_log::HarvestFigures& f) {
  nlohmann::json times = nlohmann::json::array();
  for (const harvest_log::FruitTime& t : f.fruit_times) {
    times.push_back({{"end_us", t.end_us},
                     {"automatic_s", t.automatic_s},
                     {"operator_s", t.operator_known ? nlohmann::json(t.operator_s) : nullptr}});
  }
  return times;
}

nlohmann::json ServosJson(const harvest_log::HarvestFigures& f) {
  nlohmann::json servos = nlohmann::json::array();
  for (const harvest_log::ServoTrace& s : f.servos) {
    servos.push_back({{"name", s.name},
                      {"end_us", s.end_us},
                      {"peak_temperature_c", s.peak_temperature_c},
                      {"peak_load", s.peak_load}});
  }
  return servos;
}

}  // namespace

nlohmann::json FiguresToJson(const harvest_log::HarvestFigures& f) {
  nlohmann::json reasons = nlohmann::json::array();
  for (const harvest_log::ReasonCount& r : f.failure_reasons) {
    reasons.push_back({{"outcome", r.outcome}, {"reason", r.reason}, {"picks", r.picks}});
  }
  nlohmann::json phases = nlohmann::json::array();
  for (const harvest_log::PhaseFigures& p : f.phases)
    phases.push_back({{"phase", p.name}, {"ms", ToJson(p.ms)}});
  nlohmann::json positions = nlohmann::json::array();
  for (const harvest_log::PickPoint& p : f.positions) {
    positions.push_back({{"target_m", p.target_m}, {"completed", p.completed}});
  }
  nlohmann::json faults = nlohmann::json::array();
  for (const harvest_log::FaultCount& c : f.faults)
    faults.push_back({{"code", c.code}, {"raised", c.raised}});
  const harvest_log::SessionTotals& s = f.sessions;
  return {{"first_us", f.first_us},
          {"last_us", f.last_us},
          {"robots", f.robots},
          {"operators", f.operators},
          {"picks", f.picks},
          {"completed", f.completed},
          {"failed", f.failed},
          {"success_rate", f.success_rate},
          {"failure_reasons", reasons},
          {"per_hour", PerHourJson(f)},
          {"fruit_times", FruitTimesJson(f)},
          {"automatic_s", ToJson(f.automatic_s)},
          {"operator_s", ToJson(f.operator_s)},
          {"automatic_histogram", ToJson(f.automatic_histogram)},
          {"operator_histogram", ToJson(f.operator_histogram)},
          {"phases", phases},
          {"positions", positions},
          {"picks_without_target", f.picks_without_target},
          {"servos", ServosJson(f)},
          {"sessions",
           {{"sessions", s.sessions},
            {"tracking_s", s.tracking_s},
            {"picking_s", s.picking_s},
            {"targets_rejected", s.targets_rejected},
            {"targets_late", s.targets_late},
            {"longest_link_gap_ms", s.longest_link_gap_ms}}},
          {"faults", faults}};
}

namespace {

// A CSV field: quoted when it holds a comma, quote or line break.
std::string Field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

class CsvRows {
 public:
  CsvRows() { text_ = "figure,series,x,y\n"; }
  template <class X, class Y>
  void Add(const std::string& figure, const std::string& series, const X& x, const Y& y) {
    text_ += fmt::format("{},{},{},{}\n", Field(figure), Field(series), Field(fmt::format("{}", x)),
                         Field(fmt::format("{}", y)));
  }
  std::string Take() { return std::move(text_); }

 private:
  std::string text_;
};

void AddSummary(CsvRows& rows, const std::string& figure, const std::string& series,
                const harvest_log::Summary& s) {
  rows.Add(figure, series, "count", s.count);
  rows.Add(figure, series, "mean", s.mean);
  rows.Add(figure, series, "median", s.median);
  rows.Add(figure, series, "p10", s.p10);
  rows.Add(figure, series, "p90", s.p90);
}

void AddHistogram(CsvRows& rows, const std::string& series, const harvest_log::Histogram& h) {
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    rows.Add("cycle_time_histogram", series, static_cast<double>(i) * h.bin_s, h.counts[i]);
  }
}

}  // namespace

std::string FiguresToCsv(const harvest_log::HarvestFigures& f) {
  CsvRows rows;
  rows.Add("totals", "picks", "", f.picks);
  rows.Add("totals", "completed", "", f.completed);
  rows.Add("totals", "failed", "", f.failed);
  rows.Add("totals", "success_rate", "", f.success_rate);
  for (const harvest_log::ReasonCount& r : f.failure_reasons)
    rows.Add("failure_reasons", r.outcome, r.reason, r.picks);
  for (const harvest_log::HourCount& h : f.per_hour) {
    rows.Add("picks_per_hour", "completed", h.hour_start_us, h.completed);
    rows.Add("picks_per_hour", "failed", h.hour_start_us, h.failed);
  }
  for (const harvest_log::FruitTime& t : f.fruit_times) {
    rows.Add("time_per_fruit", "automatic_s", t.end_us, t.automatic_s);
    if (t.operator_known) rows.Add("time_per_fruit", "operator_s", t.end_us, t.operator_s);
  }
  AddSummary(rows, "time_per_fruit_summary", "automatic_s", f.automatic_s);
  AddSummary(rows, "time_per_fruit_summary", "operator_s", f.operator_s);
  AddHistogram(rows, "automatic_s", f.automatic_histogram);
  AddHistogram(rows, "operator_s", f.operator_histogram);
  for (const harvest_log::PhaseFigures& p : f.phases) AddSummary(rows, "phase_ms", p.name, p.ms);
  for (const harvest_log::PickPoint& p : f.positions) {
    const std::string series = p.completed ? "completed" : "failed";
    rows.Add("pick_position_top", series, p.target_m[0], p.target_m[1]);
    rows.Add("pick_position_side", series, p.target_m[0], p.target_m[2]);
  }
  for (const harvest_log::ServoTrace& s : f.servos) {
    for (std::size_t i = 0; i < s.end_us.size(); ++i) {
      rows.Add("servo_peak_temperature_c", s.name, s.end_us[i], s.peak_temperature_c[i]);
      rows.Add("servo_peak_load", s.name, s.end_us[i], s.peak_load[i]);
    }
  }
  for (const harvest_log::FaultCount& c : f.faults) rows.Add("faults_raised", c.code, "", c.raised);
  return rows.Take();
}

}  // namespace handpick::report
