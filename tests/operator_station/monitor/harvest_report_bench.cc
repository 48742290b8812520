// What the harvest log and its report cost, each against a floor measured in the same run:
//  - writing: rows per second through HarvestLogWriter (the robot's queue and thread) against
//    HarvestLogDb::Write of the same batches on the caller's thread (SQLite with fsync, the floor);
//  - the report of a synthetic day (two robots, --hours each): figures and page against reading
//    the rows alone. Target: the page of a 10-hour day in <= 5 s.
//   harvest_report_bench [--hours 10] [--rows 20000] [--batch 100] [--json]
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "operator_station/monitor/report/harvest_report_page.h"
#include "shared/harvest_log/harvest_figures.h"
#include "shared/harvest_log/harvest_log_db.h"
#include "shared/harvest_log/harvest_log_writer.h"
#include "tests/operator_station/monitor/synthetic_harvest_day.h"

namespace {

using namespace handpick;
using Clock = std::chrono::steady_clock;

constexpr double kReportTargetS = 5;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

harvest_log::PickRow Row(std::uint32_t n) {
  harvest_log::PickRow p;
  std::strcpy(p.robot_id.data(), "bench");
  p.session_id = 1;
  p.pick_number = n;
  p.start_us = 1'800'000'000'000'000 + static_cast<std::int64_t>(n) * 20'000'000;
  p.end_us = p.start_us + 12'000'000;
  std::strcpy(p.outcome.data(), "OUTCOME_COMPLETED");
  return p;
}

// Rows per second: the same `rows` in batches of `batch` committed directly, then through the
// writer (Put a batch, wait for its commit, as the robot's loop never does but the figure needs).
nlohmann::json MeasureWriting(const std::filesystem::path& dir, std::uint32_t rows,
                              std::uint32_t batch) {
  double direct_s = 0;
  {
    harvest_log::HarvestLogDb db(dir / "direct.sqlite");
    std::vector<harvest_log::LogRow> pending;
    const auto start = Clock::now();
    for (std::uint32_t n = 1; n <= rows; ++n) {
      pending.emplace_back(Row(n));
      if (pending.size() == batch || n == rows) {
        db.Write(pending);
        pending.clear();
      }
    }
    direct_s = Since(start);
  }
  harvest_log::HarvestLogWriter writer(dir / "writer.sqlite", {}, [] { return std::int64_t{0}; });
  const auto start = Clock::now();
  for (std::uint32_t n = 1; n <= rows; ++n) {
    writer.Put(Row(n));
    if (n % batch == 0) writer.Flush();
  }
  writer.Flush();
  const double writer_s = Since(start);
  return {{"rows", rows},
          {"batch", batch},
          {"direct_rows_per_s", rows / direct_s},
          {"writer_rows_per_s", writer.written() / writer_s},
          {"writer_dropped", writer.dropped()},
          {"writer_over_direct", (writer.written() / writer_s) / (rows / direct_s)}};
}

nlohmann::json MeasureReport(const std::filesystem::path& dir, double hours) {
  const auto db_path = dir / "day.sqlite";
  testing::SyntheticDay day;
  day.hours = hours;
  const auto counts = testing::WriteSyntheticDay(db_path, day);
  const harvest_log::HarvestLogDb db(db_path, harvest_log::HarvestLogDb::Mode::kReadOnly);
  auto start = Clock::now();
  const auto picks = db.Picks({});
  const auto sessions = db.Sessions({});
  const auto faults = db.Faults({});
  const double read_s = Since(start);
  start = Clock::now();
  const auto figures = harvest_log::ComputeFigures(picks, sessions, faults);
  const std::string page = report::ReportPage(figures, {db_path.string(), "all rows", 0});
  const double draw_s = Since(start);
  return {{"hours", hours},
          {"picks", counts.picks},
          {"read_s", read_s},
          {"figures_and_page_s", draw_s},
          {"report_s", read_s + draw_s},
          {"report_over_read", (read_s + draw_s) / read_s},
          {"page_bytes", page.size()},
          {"target_s", kReportTargetS},
          {"target_met", read_s + draw_s <= kReportTargetS}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"What the harvest log and its report cost", "harvest_report_bench"};
  double hours = 10;
  std::uint32_t rows = 20000;
  std::uint32_t batch = 100;
  bool json = false;
  app.add_option("--hours", hours, "Hours of the synthetic day, per robot")
      ->check(CLI::Range(0.1, 240.0));
  app.add_option("--rows", rows, "Rows written in the writing test")
      ->check(CLI::Range(100, 10'000'000));
  app.add_option("--batch", batch, "Rows per commit")->check(CLI::Range(1, 256));
  app.add_flag("--json", json, "One JSON line");
  CLI11_PARSE(app, argc, argv);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("harvest-report-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  try {
    const nlohmann::json writing = MeasureWriting(dir, rows, batch);
    const nlohmann::json reporting = MeasureReport(dir, hours);
    std::filesystem::remove_all(dir);
    if (json) {
      std::printf("%s\n",
                  nlohmann::json({{"writing", writing}, {"report", reporting}}).dump().c_str());
    } else {
      std::printf(
          "writing %u rows, %u per commit: direct %.0f rows/s, through the writer %.0f rows/s "
          "(x%.2f of direct), %llu dropped\n",
          rows, batch, writing["direct_rows_per_s"].get<double>(),
          writing["writer_rows_per_s"].get<double>(), writing["writer_over_direct"].get<double>(),
          writing["writer_dropped"].get<unsigned long long>());
      std::printf(
          "report of %.0f h x 2 robots (%zu picks): read %.3f s, figures and page %.3f s, "
          "total %.3f s = x%.2f of reading (target <= %.0f s: %s), page %.1f MB\n",
          hours, reporting["picks"].get<std::size_t>(), reporting["read_s"].get<double>(),
          reporting["figures_and_page_s"].get<double>(), reporting["report_s"].get<double>(),
          reporting["report_over_read"].get<double>(), kReportTargetS,
          reporting["target_met"].get<bool>() ? "met" : "NOT met",
          reporting["page_bytes"].get<double>() / 1e6);
    }
    return reporting["target_met"].get<bool>() ? 0 : 1;
  } catch (const std::exception& e) {
    std::filesystem::remove_all(dir);
    std::fprintf(stderr, "harvest_report_bench: %s\n", e.what());
    return 1;
  }
}
