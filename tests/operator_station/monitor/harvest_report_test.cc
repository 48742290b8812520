// `handpick-monitor report` as a process on a 10-hour synthetic day of two robots (thousands of
// picks): its JSON equals the figures computed here straight from the file with SQL, its page
// opens in headless Chromium without errors or fetches and shows the same totals, its CSV holds
// them too, and bad input is refused with a clear message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/operator_station/monitor/synthetic_harvest_day.h"
#include "tests/support/built_program.h"
#include "tests/support/js_checks.h"
#include "tests/support/process_run.h"

namespace handpick::testing {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

// The report has 5 s to build in the benchmark; a loaded test machine gets far more.
constexpr auto kReportTimeout = 120s;

// One SQL query's rows, every column as text (NULL as "").
std::vector<std::vector<std::string>> Query(const std::filesystem::path& db,
                                            const std::string& sql) {
  sqlite3* handle = nullptr;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << "cannot open " << db;
    return {};
  }
  std::vector<std::vector<std::string>> rows;
  char* error = nullptr;
  const auto collect = [](void* out, int n, char** values, char**) {
    auto& table = *static_cast<std::vector<std::vector<std::string>>*>(out);
    auto& row = table.emplace_back();
    for (int i = 0; i < n; ++i) row.emplace_back(values[i] ? values[i] : "");
    return 0;
  };
  if (sqlite3_exec(handle, sql.c_str(), collect, &rows, &error) != SQLITE_OK) {
    ADD_FAILURE() << sql << ": " << (error ? error : "?");
    sqlite3_free(error);
  }
  sqlite3_close(handle);
  return rows;
}

double Number(const std::filesystem::path& db, const std::string& sql) {
  const auto rows = Query(db, sql);
  return rows.empty() || rows[0].empty() || rows[0][0].empty() ? NAN : std::stod(rows[0][0]);
}

class HarvestReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                     ("handpick-report-" + std::to_string(::getpid())));
    std::filesystem::remove_all(*dir_);
    std::filesystem::create_directories(*dir_);
    counts_ = WriteSyntheticDay(Db(), SyntheticDay{});
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::filesystem::path Db() { return *dir_ / "harvest-log.sqlite"; }

  ProcessResult Report(std::vector<std::string> args) {
    args.insert(args.begin(), "report");
    return RunProcess(BuiltProgram(HANDPICK_MONITOR_PROGRAM), args, kReportTimeout);
  }
  nlohmann::json ReportJson(std::vector<std::string> args) {
    args.push_back("--json");
    const ProcessResult r = Report(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out, nullptr, false);
  }

  static std::filesystem::path* dir_;
  static SyntheticDayCounts counts_;
};
std::filesystem::path* HarvestReportTest::dir_ = nullptr;
SyntheticDayCounts HarvestReportTest::counts_;

constexpr const char* kCompleted = "outcome = 'OUTCOME_COMPLETED'";

TEST_F(HarvestReportTest, TheFiguresEqualThoseComputedFromTheFileWithSql) {
  ASSERT_GT(counts_.picks, 2000u) << "a day of thousands of picks";
  const nlohmann::json f = ReportJson({Db().string()});
  ASSERT_FALSE(f.is_discarded());
  const auto db = Db();
  EXPECT_EQ(f["picks"], Number(db, "SELECT count(*) FROM picks"));
  EXPECT_EQ(f["completed"],
            Number(db, std::string("SELECT count(*) FROM picks WHERE ") + kCompleted));
  EXPECT_EQ(f["robots"], nlohmann::json({"arm1", "arm2"}));
  EXPECT_EQ(f["operators"], nlohmann::json({"Ana", "Ben"}));

  std::map<std::int64_t, std::pair<int, int>> hours;  // hour -> completed, failed
  for (const auto& row : Query(db,
                               "SELECT end_us / 3600000000 * 3600000000, sum(outcome = "
                               "'OUTCOME_COMPLETED'), sum(outcome <> 'OUTCOME_COMPLETED') "
                               "FROM picks GROUP BY 1")) {
    hours[std::stoll(row[0])] = {std::stoi(row[1]), std::stoi(row[2])};
  }
  std::map<std::int64_t, std::pair<int, int>> reported;
  for (const auto& h : f["per_hour"]) {
    if (h["completed"] != 0 || h["failed"] != 0)
      reported[h["hour_start_us"]] = {h["completed"], h["failed"]};
  }
  EXPECT_EQ(reported, hours);
  EXPECT_GE(hours.size(), 10u);

  std::map<std::string, int> reasons;
  for (const auto& row :
       Query(db, std::string("SELECT outcome || ': ' || reason, count(*) FROM picks "
                             "WHERE NOT ") +
                     kCompleted + " GROUP BY 1")) {
    reasons[row[0]] = std::stoi(row[1]);
  }
  std::map<std::string, int> reported_reasons;
  for (const auto& r : f["failure_reasons"]) {
    reported_reasons[r["outcome"].get<std::string>() + ": " + r["reason"].get<std::string>()] =
        r["picks"];
  }
  EXPECT_EQ(reported_reasons, reasons);

  EXPECT_NEAR(f["automatic_s"]["mean"].get<double>(),
              Number(db, std::string("SELECT avg((end_us - start_us) / 1e6) FROM picks WHERE ") +
                             kCompleted),
              1e-9);
  // The operator's time: since the previous pick of the same session ended, breaks left out.
  const std::string targeting =
      "WITH t AS (SELECT outcome, (start_us - lag(end_us) OVER (PARTITION BY robot_id, session_id "
      "ORDER BY start_us)) / 1e6 AS gap FROM picks) SELECT {} FROM t WHERE outcome = "
      "'OUTCOME_COMPLETED' AND gap BETWEEN 0 AND 300";
  EXPECT_NEAR(f["operator_s"]["mean"].get<double>(),
              Number(db, std::string(targeting).replace(targeting.find("{}"), 2, "avg(gap)")),
              1e-9);
  EXPECT_EQ(f["operator_s"]["count"],
            Number(db, std::string(targeting).replace(targeting.find("{}"), 2, "count(*)")));
  int histogram_total = 0;
  for (int c : f["automatic_histogram"]["counts"]) histogram_total += c;
  EXPECT_EQ(histogram_total, f["completed"]);

  const char* phases[] = {"grip_ms",      "cut_ms",     "twist_ms", "retreat_ms",
                          "to_basket_ms", "release_ms", "return_ms"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(
        f["phases"][i]["ms"]["mean"].get<double>(),
        Number(db, std::string("SELECT avg(") + phases[i] + ") FROM picks WHERE " + kCompleted),
        1e-6)
        << phases[i];
  }
  EXPECT_EQ(f["positions"].size(),
            Number(db, "SELECT count(*) FROM picks WHERE target_x_m IS NOT NULL"));
  EXPECT_NEAR(f["sessions"]["tracking_s"].get<double>(),
              Number(db, "SELECT sum(tracking_s) FROM sessions"), 1e-6);
  EXPECT_EQ(f["sessions"]["sessions"], Number(db, "SELECT count(*) FROM sessions"));
  int faults = 0;
  for (const auto& c : f["faults"]) faults += c["raised"].get<int>();
  EXPECT_EQ(faults, Number(db, "SELECT count(*) FROM faults WHERE active"));
  EXPECT_EQ(f["servos"].size(), 6u);
  EXPECT_EQ(f["servos"][0]["peak_temperature_c"].size(), f["picks"]);
}

TEST_F(HarvestReportTest, ARobotFilterKeepsThatRobotOnly) {
  const nlohmann::json f = ReportJson({Db().string(), "--robot", "arm2"});
  EXPECT_EQ(f["robots"], nlohmann::json({"arm2"}));
  EXPECT_EQ(f["picks"], Number(Db(), "SELECT count(*) FROM picks WHERE robot_id = 'arm2'"));
}

TEST_F(HarvestReportTest, ThePageOpensInChromiumWithoutErrorsOrFetchesAndShowsTheTotals) {
  const std::filesystem::path page = *dir_ / "report.html";
  const auto started = std::chrono::steady_clock::now();
  const ProcessResult r = Report({Db().string(), "--out", page.string()});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(page.string()));
  RecordProperty("report_build_s", std::to_string(seconds));
  std::cout << "report of " << counts_.picks << " picks built in " << seconds << " s\n";
  EXPECT_FALSE(std::filesystem::exists(page.string() + ".partial"));

  if (access("/usr/bin/chromium", X_OK) != 0)
    GTEST_SKIP() << "needs /usr/bin/chromium (apt-get install chromium)";
  if (const auto why = JsChecksUnavailable("playwright-core")) GTEST_SKIP() << *why;
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  const std::string script =
      (std::filesystem::path(source ? source : ".") / "tests/js/report_page_check.mjs").string();
  const ProcessResult seen =
      RunProcess("/usr/bin/env", {"node", script, "--page", page.string()}, 120s);
  ASSERT_EQ(seen.exit_code, 0) << seen.err;
  const auto check = nlohmann::json::parse(seen.out, nullptr, false);
  ASSERT_FALSE(check.is_discarded()) << seen.out;
  EXPECT_TRUE(check["ok"].get<bool>()) << check["problems"].dump();
  EXPECT_GE(check["figures"].get<int>(), 9)
      << "per hour, 2 histograms, over the day, phases, 2 views, 2 servo";
  EXPECT_EQ(check["empty_figures"], 0);
  const nlohmann::json f = ReportJson({Db().string()});
  EXPECT_EQ(check["tiles"]["picks-completed"], std::to_string(f["completed"].get<int>()));
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.1f %%", 100 * f["success_rate"].get<double>());
  EXPECT_EQ(check["tiles"]["success-rate"], rate);
  EXPECT_EQ(check["failure_rows"], f["failure_reasons"].size());
  EXPECT_GE(check["marks"].get<std::size_t>(), f["positions"].size() * 2)
      << "every pick in both views";
}

TEST_F(HarvestReportTest, TheCsvHoldsTheSameTotals) {
  const ProcessResult r = Report({Db().string(), "--csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "figure,series,x,y");
  const auto picks = static_cast<long>(Number(Db(), "SELECT count(*) FROM picks"));
  EXPECT_THAT(r.out, HasSubstr("\ntotals,picks,," + std::to_string(picks) + "\n"));
  EXPECT_THAT(r.out, HasSubstr("pick_position_side,completed,"));
}

TEST_F(HarvestReportTest, BadInputIsRefusedWithWhatIsWrongAndNothingIsWritten) {
  const std::filesystem::path page = *dir_ / "never.html";
  ProcessResult r = Report({(*dir_ / "missing.sqlite").string(), "--out", page.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("does not exist"));

  const std::filesystem::path junk = *dir_ / "junk.sqlite";
  std::ofstream(junk) << std::string(8192, 'x');
  r = Report({junk.string(), "--out", page.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("damaged or not SQLite"));

  const std::filesystem::path newer = *dir_ / "newer.sqlite";
  std::filesystem::copy_file(Db(), newer);
  Query(newer.string() + "", "SELECT 1");  // readable before
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(newer.c_str(), &handle), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(handle, "PRAGMA user_version = 99", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(handle);
  r = Report({newer.string(), "--out", page.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("newer than this build reads"));

  r = Report({Db().string(), "--since", "yesterday-ish"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is not a time"));
  r = Report({Db().string(), "--json", "--csv"});
  EXPECT_EQ(r.exit_code, 2);
  r = Report({Db().string(), "--out", (*dir_ / "no-such-folder" / "r.html").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot write"));
  EXPECT_FALSE(std::filesystem::exists(page));
}

}  // namespace
}  // namespace handpick::testing
