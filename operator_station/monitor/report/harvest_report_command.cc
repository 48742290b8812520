#include "operator_station/monitor/report/harvest_report_command.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "operator_station/monitor/harvest_log_command.h"
#include "operator_station/monitor/report/harvest_figures_export.h"
#include "operator_station/monitor/report/harvest_report_page.h"
#include "shared/app/program.h"
#include "shared/dds/wall_clock.h"
#include "shared/harvest_log/harvest_figures.h"
#include "shared/harvest_log/harvest_log_db.h"

namespace handpick::report {
namespace {

constexpr const char* kDefaultPage = "harvest-report.html";

// Writes beside the target and renames, so a reader never sees half a report and a failed write
// leaves the previous one.
bool WriteFile(const std::filesystem::path& path, const std::string& text, std::string* error) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    file << text;
    file.close();
    if (!file) {
      *error = "cannot write " + partial.string() + " (check the folder exists and is writable)";
      std::filesystem::remove(partial);
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    *error = "cannot move " + partial.string() + " to " + path.string() + ": " + ec.message();
    return false;
  }
  return true;
}

std::string Span(const ReportFlags& flags) {
  if (flags.since.empty() && flags.until.empty()) return "all rows";
  std::string span;
  if (!flags.since.empty()) span += "since " + flags.since;
  if (!flags.until.empty()) span += (span.empty() ? "until " : " until ") + flags.until;
  return span;
}

}  // namespace

CLI::App* AddReportCommand(CLI::App& app, ReportFlags& flags) {
  CLI::App* report = app.add_subcommand(
      "report",
      "A harvest log's figures as one self-contained HTML page (opens offline): picks per hour, "
      "failure reasons, time per fruit (operator / automatic), phases, pick positions, servos");
  report->add_option("db", flags.db, "The harvest log (the robot's or one a monitor kept)")
      ->required();
  report->add_option("--since", flags.since,
                     "From: 45s, 90m, 2h, 1d before now, or a local time 2026-12-18T06:00");
  report->add_option("--until", flags.until, "Until, in the same forms");
  report->add_option("--robot", flags.robot, "Only this robot (default: every robot in the log)");
  report->add_option(
      "--out", flags.out,
      std::string("Where to write (default ") + kDefaultPage + "; with --json or --csv: stdout)");
  report->add_flag("--json", flags.json, "The figures as one JSON document instead of the page");
  report->add_flag("--csv", flags.csv, "The figures as CSV (figure, series, x, y) instead");
  report->footer("Pick times are the robot's wall clock; hours are shown in local time.");
  return report;
}

int RunReportCommand(const ReportFlags& flags, std::ostream& out) {
  if (flags.json && flags.csv) {
    std::cerr << "handpick-monitor report: give --json or --csv, not both\n";
    return app::kExitUsage;
  }
  harvest_log::RowFilter filter;
  filter.robot_id = flags.robot;
  std::string error;
  const std::int64_t now_us = dds::WallClockMicros();
  filter.since_us = monitor::ParseLogTime(flags.since, now_us, &error);
  if (error.empty()) filter.until_us = monitor::ParseLogTime(flags.until, now_us, &error);
  if (!error.empty()) {
    std::cerr << "handpick-monitor report: " << error << '\n';
    return app::kExitUsage;
  }
  try {
    const harvest_log::HarvestLogDb db(flags.db, harvest_log::HarvestLogDb::Mode::kReadOnly);
    const harvest_log::HarvestFigures figures =
        harvest_log::ComputeFigures(db.Picks(filter), db.Sessions(filter), db.Faults(filter));
    std::string text;
    if (flags.json) {
      text = FiguresToJson(figures).dump() + "\n";
    } else if (flags.csv) {
      text = FiguresToCsv(figures);
    } else {
      text = ReportPage(figures, {flags.db, Span(flags), now_us});
    }
    const bool to_stdout = flags.out.empty() && (flags.json || flags.csv);
    if (to_stdout) {
      out << text << std::flush;
      return app::kExitOk;
    }
    const std::string path = flags.out.empty() ? kDefaultPage : flags.out;
    if (!WriteFile(path, text, &error)) {
      std::cerr << "handpick-monitor report: " << error << '\n';
      return app::kExitFailure;
    }
    out << "handpick-monitor: wrote " << path << " (" << figures.picks << " picks, "
        << figures.completed << " completed)\n";
    return app::kExitOk;
  } catch (const harvest_log::HarvestLogError& e) {
    std::cerr << "handpick-monitor report: " << e.what() << '\n';
    return app::kExitFailure;
  }
}

}  // namespace handpick::report
