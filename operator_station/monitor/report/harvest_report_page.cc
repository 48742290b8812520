#include "operator_station/monitor/report/harvest_report_page.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "operator_station/monitor/report/local_time.h"
#include "operator_station/monitor/report/svg_plot.h"

namespace handpick::report {
namespace {

// Colours told apart by colour-blind readers (Okabe-Ito), and marks that differ in shape too.
constexpr const char* kGood = "#009E73";
constexpr const char* kBad = "#D55E00";
constexpr const char* kOperator = "#0072B2";
constexpr const char* kAutomatic = "#E69F00";
constexpr const char* kServoColours[] = {"#0072B2", "#E69F00", "#009E73",
                                         "#CC79A7", "#56B4E9", "#D55E00"};
constexpr double kPageHourUs = 3.6e9;

constexpr const char* kStyle = R"css(
body{font:14px system-ui,sans-serif;margin:24px;color:#222;max-width:1200px}
h1{font-size:22px;margin:0 0 4px}h2{font-size:16px;margin:28px 0 8px}
.meta{color:#666;margin-bottom:16px}
.tiles{display:flex;flex-wrap:wrap;gap:12px}
.tile{border:1px solid #ddd;border-radius:6px;padding:10px 16px;min-width:130px}
.tile b{display:block;font-size:24px}.tile span{color:#666}
.row{display:flex;flex-wrap:wrap;gap:16px}
svg{border:1px solid #eee;background:#fff;font-size:11px}
svg .title{font-size:13px;font-weight:600}svg .grid{stroke:#eee}svg .label{fill:#555}
table{border-collapse:collapse}td,th{padding:3px 10px;text-align:left;border-bottom:1px solid #eee}
td.n{text-align:right}.bar{background:#D55E00;height:10px;display:inline-block}
.none{color:#888;font-style:italic}
)css";

// A report's instants to the minute.
std::string LocalTime(std::int64_t us) { return LocalTimeText(us, "%Y-%m-%d %H:%M"); }

std::string Tile(const char* id, const std::string& value, const char* what) {
  return fmt::format(R"(<div class="tile"><b id="{}">{}</b><span>{}</span></div>)", id,
                     Escape(value), what);
}

std::string Tiles(const harvest_log::HarvestFigures& f) {
  const auto seconds = [](const harvest_log::Summary& s) {
    return s.count > 0 ? fmt::format("{:.1f} s", s.mean) : std::string("–");
  };
  return "<div class=\"tiles\">" +
         Tile("picks-completed", std::to_string(f.completed), "fruits picked") +
         Tile("picks-failed", std::to_string(f.failed), "picks failed") +
         Tile("success-rate", f.picks > 0 ? fmt::format("{:.1f} %", 100 * f.success_rate) : "–",
              "success rate") +
         Tile("operator-mean", seconds(f.operator_s), "operator time per fruit (mean)") +
         Tile("automatic-mean", seconds(f.automatic_s), "automatic pick per fruit (mean)") +
         Tile("sessions", std::to_string(f.sessions.sessions), "sessions") +
         Tile("link-late", std::to_string(f.sessions.targets_late), "targets late on the link") +
         "</div>";
}

std::string PerHour(const harvest_log::HarvestFigures& f) {
  if (f.per_hour.empty()) return "<p class=\"none\">No picks in this span.</p>";
  std::uint32_t peak = 1;
  for (const harvest_log::HourCount& h : f.per_hour) peak = std::max(peak, h.completed + h.failed);
  const double first = static_cast<double>(f.per_hour.front().hour_start_us);
  SvgPlot plot("Picks per hour",
               {first, first + kPageHourUs * f.per_hour.size(), "hour (local)", true},
               {0, peak * 1.1, "picks"}, 1000, 280);
  for (const harvest_log::HourCount& h : f.per_hour) {
    const double x0 = static_cast<double>(h.hour_start_us) + kPageHourUs * 0.1;
    const double x1 = static_cast<double>(h.hour_start_us) + kPageHourUs * 0.9;
    const std::string hour = LocalTimeText(h.hour_start_us, "%H:%M");
    plot.Rect(x0, x1, 0, h.completed, kGood, fmt::format("{}: {} picked", hour, h.completed));
    plot.Rect(x0, x1, h.completed, h.completed + h.failed, kBad,
              fmt::format("{}: {} failed", hour, h.failed));
  }
  plot.Legend({{"picked", kGood}, {"failed", kBad}});
  return plot.Svg();
}

std::string FailureReasons(const harvest_log::HarvestFigures& f) {
  if (f.failure_reasons.empty()) return "<p class=\"none\">No failed picks.</p>";
  const double most = f.failure_reasons.front().picks;
  std::string rows;
  for (const harvest_log::ReasonCount& r : f.failure_reasons) {
    rows += fmt::format(
        R"(<tr><td>{}</td><td>{}</td><td class="n">{}</td><td><span class="bar" style="width:{:.0f}px"></span></td></tr>)",
        Escape(r.outcome), r.reason.empty() ? "<i>no reason given</i>" : Escape(r.reason), r.picks,
        240.0 * r.picks / most);
  }
  return "<table "
         "id=\"failure-reasons\"><tr><th>outcome</th><th>reason</th><th>picks</th><th></th></tr>" +
         rows + "</table>";
}

std::string HistogramPlot(const char* title, const harvest_log::Histogram& h, const char* colour) {
  if (h.counts.empty()) return fmt::format("<p class=\"none\">{}: no data.</p>", title);
  const std::uint32_t peak = *std::max_element(h.counts.begin(), h.counts.end());
  SvgPlot plot(title, {0, h.bin_s * h.counts.size(), "seconds per fruit"},
               {0, peak * 1.1, "fruits"}, 490, 260);
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    const double x0 = h.bin_s * static_cast<double>(i);
    const bool rest = i + 1 == h.counts.size();
    plot.Rect(x0 + h.bin_s * 0.05, x0 + h.bin_s * 0.95, 0, h.counts[i], colour,
              fmt::format("{:g}{} s: {}", x0,
                          rest ? " and more" : fmt::format("–{:g}", x0 + h.bin_s), h.counts[i]));
  }
  return plot.Svg();
}

std::string FruitTimesOverDay(const harvest_log::HarvestFigures& f) {
  if (f.fruit_times.empty()) return "";
  double top = 1;
  for (const harvest_log::FruitTime& t : f.fruit_times) {
    top = std::max({top, t.automatic_s, t.operator_known ? t.operator_s : 0.0});
  }
  SvgPlot plot(
      "Time per fruit over the day",
      {static_cast<double>(f.first_us), static_cast<double>(f.last_us), "time (local)", true},
      {0, top * 1.05, "seconds"}, 1000, 300);
  for (const harvest_log::FruitTime& t : f.fruit_times) {
    plot.Mark(static_cast<double>(t.end_us), t.automatic_s, kAutomatic, false);
    if (t.operator_known) plot.Mark(static_cast<double>(t.end_us), t.operator_s, kOperator, true);
  }
  plot.Legend({{"automatic pick (dots)", kAutomatic}, {"operator targeting (crosses)", kOperator}});
  return plot.Svg();
}

std::string Phases(const harvest_log::HarvestFigures& f) {
  AxisSpec x{0, static_cast<double>(f.phases.size()), "phase"};
  double top = 1;
  for (const harvest_log::PhaseFigures& p : f.phases) {
    x.categories.push_back(p.name);
    top = std::max(top, p.ms.p90);
  }
  SvgPlot plot("Phase durations of completed picks: mean, bar; 10th–90th percentile, line", x,
               {0, top * 1.1, "ms"}, 1000, 280);
  for (std::size_t i = 0; i < f.phases.size(); ++i) {
    const harvest_log::Summary& s = f.phases[i].ms;
    const double c = static_cast<double>(i);
    plot.Rect(c + 0.25, c + 0.75, 0, s.mean, kAutomatic,
              fmt::format("{}: mean {:.0f} ms, median {:.0f} ms, 10–90 % {:.0f}–{:.0f} ms",
                          f.phases[i].name, s.mean, s.median, s.p10, s.p90));
    plot.Line({c + 0.5, c + 0.5}, {s.p10, s.p90}, "#333");
  }
  return plot.Svg();
}

// Both views share one scale so distances read the same.
std::string Positions(const harvest_log::HarvestFigures& f) {
  if (f.positions.empty()) {
    return "<p class=\"none\">No pick targets in this span (the log keeps them from schema 2 "
           "on).</p>";
  }
  double lo = f.positions.front().target_m[0];
  double hi = lo;
  for (const harvest_log::PickPoint& p : f.positions) {
    for (double v : p.target_m) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  const double pad = std::max(0.02, (hi - lo) * 0.05);
  const auto view = [&](const char* title, std::size_t vertical, const char* label) {
    SvgPlot plot(title, {lo - pad, hi + pad, "x forward (m)"}, {lo - pad, hi + pad, label}, 490,
                 460);
    for (const harvest_log::PickPoint& p : f.positions) {
      plot.Mark(p.target_m[0], p.target_m[vertical], p.completed ? kGood : kBad, !p.completed);
    }
    plot.Legend({{"picked", kGood}, {"failed (x)", kBad}});
    return plot.Svg();
  };
  std::string note;
  if (f.picks_without_target > 0) {
    note = fmt::format("<p class=\"none\">{} picks without a known target are not drawn.</p>",
                       f.picks_without_target);
  }
  return "<div class=\"row\">" + view("From above", 1, "y left (m)") +
         view("From the side", 2, "z up (m)") + "</div>" + note;
}

// A day's picks are thousands of points per servo: each line shows the highest peak per slice
// of the span (kServoSlices of them), which keeps the warming trend and the worst moments.
constexpr std::size_t kServoSlices = 120;

struct Slices {
  std::vector<double> time_us;
  std::vector<double> highest;
};

Slices HighestPerSlice(const harvest_log::ServoTrace& s, const std::vector<double>& values,
                       double first, double last) {
  Slices out;
  const double width = std::max(1.0, (last - first) / kServoSlices);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double slice = std::floor((static_cast<double>(s.end_us[i]) - first) / width);
    const double mid = first + (slice + 0.5) * width;
    if (out.time_us.empty() || out.time_us.back() != mid) {
      out.time_us.push_back(mid);
      out.highest.push_back(values[i]);
    } else {
      out.highest.back() = std::max(out.highest.back(), values[i]);
    }
  }
  return out;
}

std::string ServoPlot(const harvest_log::HarvestFigures& f, bool temperature) {
  if (f.servos.empty() || f.servos.front().end_us.empty()) {
    return "<p class=\"none\">No servo readings during picks.</p>";
  }
  const auto first = static_cast<double>(f.first_us);
  const auto last = static_cast<double>(f.last_us);
  double top = temperature ? 20 : 0.1;
  for (const harvest_log::ServoTrace& s : f.servos) {
    for (double v : temperature ? s.peak_temperature_c : s.peak_load) top = std::max(top, v);
  }
  const double slice_min = (last - first) / kServoSlices / 60e6;
  SvgPlot plot(fmt::format("Servo peak {}, highest per {:.0f} min",
                           temperature ? "temperature" : "load", std::max(1.0, slice_min)),
               {first, last, "time (local)", true},
               {0, top * 1.1, temperature ? "°C" : "fraction of maximum torque"}, 1000, 300);
  std::vector<std::pair<std::string, const char*>> legend;
  for (std::size_t i = 0; i < f.servos.size(); ++i) {
    const harvest_log::ServoTrace& s = f.servos[i];
    const Slices slices =
        HighestPerSlice(s, temperature ? s.peak_temperature_c : s.peak_load, first, last);
    plot.Line(slices.time_us, slices.highest, kServoColours[i % 6]);
    legend.emplace_back(s.name, kServoColours[i % 6]);
  }
  plot.Legend(legend);
  return plot.Svg();
}

std::string SessionsAndFaults(const harvest_log::HarvestFigures& f) {
  const harvest_log::SessionTotals& s = f.sessions;
  std::string out = fmt::format(
      "<table id=\"sessions\"><tr><td>sessions</td><td class=\"n\">{}</td></tr>"
      "<tr><td>tracking (targeting), h</td><td class=\"n\">{:.2f}</td></tr>"
      "<tr><td>picking, h</td><td class=\"n\">{:.2f}</td></tr>"
      "<tr><td>targets refused by the robot</td><td class=\"n\">{}</td></tr>"
      "<tr><td>of those late on the link</td><td class=\"n\">{}</td></tr>"
      "<tr><td>longest link gap, ms</td><td class=\"n\">{:.0f}</td></tr></table>",
      s.sessions, s.tracking_s / 3600, s.picking_s / 3600, s.targets_rejected, s.targets_late,
      s.longest_link_gap_ms);
  out += "<h2>Faults raised</h2>";
  if (f.faults.empty()) return out + "<p class=\"none\">No faults.</p>";
  out += "<table id=\"faults\"><tr><th>code</th><th>raised</th></tr>";
  for (const harvest_log::FaultCount& c : f.faults) {
    out += fmt::format("<tr><td>{}</td><td class=\"n\">{}</td></tr>", Escape(c.code), c.raised);
  }
  return out + "</table>";
}

}  // namespace

std::string ReportPage(const harvest_log::HarvestFigures& f, const ReportHeading& heading) {
  std::string robots;
  for (const std::string& r : f.robots) robots += (robots.empty() ? "" : ", ") + r;
  std::string operators;
  for (const std::string& o : f.operators) operators += (operators.empty() ? "" : ", ") + o;
  const std::string span =
      f.picks > 0 ? LocalTime(f.first_us) + " – " + LocalTime(f.last_us) : "no picks";
  return "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width\">"
         "<title>Harvest report " +
         Escape(span) + "</title><style>" + kStyle + "</style></head><body>" +
         "<h1>Harvest report</h1><div class=\"meta\">" + Escape(span) +
         " · robots: " + Escape(robots.empty() ? "none" : robots) + " · " + Escape(heading.span) +
         " · from " + Escape(heading.source) + " · made " +
         Escape(LocalTime(heading.generated_us)) + "</div>" + Tiles(f) + "<h2>Picks per hour</h2>" +
         PerHour(f) + "<h2>Why picks failed</h2>" + FailureReasons(f) +
         "<h2>Time per fruit: operator targeting and automatic pick</h2>" + "<div class=\"row\">" +
         HistogramPlot("Operator targeting", f.operator_histogram, kOperator) +
         HistogramPlot("Automatic pick", f.automatic_histogram, kAutomatic) + "</div>" +
         "<p class=\"none\">Operator time: from the end of the previous pick of the session to the "
         "start of this one; gaps over " +
         fmt::format("{:g}", harvest_log::kBreakSeconds) +
         " s are breaks and the first pick of a session is not counted.</p>" +
         FruitTimesOverDay(f) + "<h2>Phases</h2>" + Phases(f) +
         "<h2>Where the picks were (arm base frame)</h2>" + Positions(f) + "<h2>Servos</h2>" +
         ServoPlot(f, true) + ServoPlot(f, false) + "<h2>Sessions</h2>" + SessionsAndFaults(f) +
         "</body></html>\n";
}

}  // namespace handpick::report
