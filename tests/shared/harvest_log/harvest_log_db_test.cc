#include "shared/harvest_log/harvest_log_db.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "tests/shared/harvest_log/harvest_log_fixture.h"

namespace handpick::harvest_log {
namespace {

using ::testing::HasSubstr;

template <std::size_t N>
void Set(std::array<char, N>& out, const char* text) {
  out.fill('\0');
  std::strncpy(out.data(), text, N - 1);
}

PickRow Pick(std::uint32_t number, std::int64_t end_us) {
  PickRow p;
  Set(p.robot_id, "arm1");
  p.session_id = 77;
  p.pick_number = number;
  p.start_us = end_us - 9'000'000;
  p.end_us = end_us;
  Set(p.outcome, "OUTCOME_COMPLETED");
  for (std::size_t i = 0; i < kPhaseCount; ++i) p.phase_ms[i] = 100.0 * (i + 1);
  p.cutter_on_ms = 640;
  p.peak_load = {0.1, 0.5, 0.25, 0.05, 0.3, 0.7};
  p.peak_temperature_c = {41, 48.5, 44, 39, 36, 37};
  p.faults = 1;
  return p;
}

class HarvestLogDbTest : public HarvestLogFixture {
 protected:
  // Runs SQL on the file with the plain SQLite API, as another program would.
  void RawSql(const std::filesystem::path& file, const char* sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
};

TEST_F(HarvestLogDbTest, RowsReadBackAsWrittenAndAPickIsKeptOnce) {
  HarvestLogDb db(File());
  SessionRow session;
  Set(session.robot_id, "arm1");
  session.session_id = 77;
  session.start_us = 1'000;
  session.end_us = 2'000;
  session.picks = 1;
  FaultRow fault;
  Set(fault.robot_id, "arm1");
  fault.session_id = 77;
  fault.seq = 3;
  fault.time_us = 5'000'000;
  Set(fault.code, "FAULT_SERVO_OVER_TEMPERATURE");
  Set(fault.severity, "SEVERITY_ERROR");
  fault.joint = 2;
  fault.pick_number = 1;
  Set(fault.text, "elbow: servo overheat, 85 degC");
  const LogRow rows[] = {Pick(1, 10'000'000), session, fault, Pick(1, 10'000'000)};
  db.Write(rows);
  session.end_us = 3'000;
  session.picks = 2;
  const LogRow later[] = {session, Pick(2, 20'000'000)};
  db.Write(later);

  const auto picks = db.Picks({});
  ASSERT_EQ(picks.size(), 2u) << "the same pick written twice (robot and monitor) is kept once";
  const PickRow expected = Pick(1, 10'000'000);
  EXPECT_EQ(View(picks[0].robot_id), "arm1");
  EXPECT_EQ(picks[0].pick_number, 1u);
  EXPECT_EQ(picks[0].start_us, expected.start_us);
  EXPECT_EQ(View(picks[0].outcome), "OUTCOME_COMPLETED");
  EXPECT_EQ(picks[0].phase_ms, expected.phase_ms);
  EXPECT_EQ(picks[0].peak_load, expected.peak_load);
  EXPECT_EQ(picks[0].peak_temperature_c, expected.peak_temperature_c);
  EXPECT_DOUBLE_EQ(picks[0].cutter_on_ms, 640);
  const auto sessions = db.Sessions({});
  ASSERT_EQ(sessions.size(), 1u) << "a session's newer row replaces the older";
  EXPECT_EQ(sessions[0].picks, 2u);
  EXPECT_EQ(sessions[0].end_us, 3'000);
  const auto faults = db.Faults({});
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(View(faults[0].code), "FAULT_SERVO_OVER_TEMPERATURE");
  EXPECT_EQ(faults[0].joint, 2);
  EXPECT_EQ(View(faults[0].text), "elbow: servo overheat, 85 degC");
  EXPECT_EQ(db.IntegrityCheck(), "ok");
}

TEST_F(HarvestLogDbTest, APickKeepsItsOperatorTargetAndJointGoalsOrThatTheyAreUnknown) {
  HarvestLogDb db(File());
  PickRow known = Pick(1, 10'000'000);
  known.joints_known = true;
  known.joint_goals_rad = {0.1, 0.7, -1.2, 0.3};
  known.target_known = true;
  known.target_m = {0.25, -0.05, 0.18};
  Set(known.station_id, "bench-1");
  Set(known.operator_name, "Ana Pereira");
  const LogRow rows[] = {known, Pick(2, 20'000'000)};
  db.Write(rows);
  const auto picks = db.Picks({});
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_TRUE(picks[0].joints_known);
  EXPECT_EQ(picks[0].joint_goals_rad, known.joint_goals_rad);
  EXPECT_TRUE(picks[0].target_known);
  EXPECT_EQ(picks[0].target_m, known.target_m);
  EXPECT_EQ(View(picks[0].station_id), "bench-1");
  EXPECT_EQ(View(picks[0].operator_name), "Ana Pereira");
  EXPECT_FALSE(picks[1].joints_known) << "stored as NULL, not as zeros";
  EXPECT_FALSE(picks[1].target_known);
}

TEST_F(HarvestLogDbTest, ALogOfSchemaOneIsMigratedAndKeepsItsRows) {
  const std::string v1 =
      "BEGIN;" + std::string(SchemaStepSql(1)) +
      "INSERT INTO picks (robot_id, session_id, pick_number, start_us, end_us, "
      "outcome, reason, grip_ms, cut_ms, twist_ms, retreat_ms, to_basket_ms, "
      "release_ms, return_ms, cutter_on_ms, peak_load, peak_temperature_c, "
      "faults) VALUES ('arm1', 77, 1, 1000, 9000, 'OUTCOME_COMPLETED', '', 1, 2, "
      "3, 4, 5, 6, 7, 8, '[0.1]', '[40]', 0);"
      "PRAGMA user_version=1; PRAGMA application_id=1213221959; COMMIT;";
  RawSql(File(), v1.c_str());
  EXPECT_THROW(HarvestLogDb(File(), HarvestLogDb::Mode::kReadOnly), HarvestLogError)
      << "a reader does not migrate";
  { HarvestLogDb migrate(File()); }
  const HarvestLogDb db(File(), HarvestLogDb::Mode::kReadOnly);
  const auto picks = db.Picks({});
  ASSERT_EQ(picks.size(), 1u);
  EXPECT_EQ(picks[0].end_us, 9000);
  EXPECT_DOUBLE_EQ(picks[0].phase_ms[6], 7);
  EXPECT_FALSE(picks[0].target_known);
  EXPECT_EQ(db.IntegrityCheck(), "ok");
}

TEST_F(HarvestLogDbTest, FiltersByTimeAndRobot) {
  HarvestLogDb db(File());
  PickRow other = Pick(1, 15'000'000);
  Set(other.robot_id, "arm2");
  const LogRow rows[] = {Pick(1, 10'000'000), Pick(2, 20'000'000), Pick(3, 30'000'000), other};
  db.Write(rows);
  EXPECT_EQ(db.Picks({.since_us = 20'000'000}).size(), 2u);
  EXPECT_EQ(db.Picks({.since_us = 15'000'000, .until_us = 25'000'000}).size(), 2u);
  EXPECT_EQ(db.Picks({.robot_id = "arm2"}).size(), 1u);
}

TEST_F(HarvestLogDbTest, RetentionDeletesOldRowsAndKeepsTheNewestPicks) {
  HarvestLogDb db(File());
  const std::int64_t day_us = 86'400'000'000;
  const std::int64_t now = 100 * day_us;
  const LogRow rows[] = {Pick(1, now - 10 * day_us), Pick(2, now - 2 * day_us),
                         Pick(3, now - day_us), Pick(4, now)};
  db.Write(rows);
  EXPECT_EQ(db.ApplyRetention({.days = 5, .max_picks = 100}, now), 1u);
  EXPECT_EQ(db.ApplyRetention({.days = 5, .max_picks = 2}, now), 1u);
  const auto picks = db.Picks({});
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_EQ(picks[0].pick_number, 3u);
  EXPECT_EQ(picks[1].pick_number, 4u);
}

TEST_F(HarvestLogDbTest, ALogOfANewerSchemaIsRefusedWithWhatToDo) {
  { HarvestLogDb db(File()); }
  RawSql(File(), "PRAGMA user_version=9");
  try {
    HarvestLogDb db(File());
    FAIL() << "opened a schema-9 log";
  } catch (const HarvestLogError& e) {
    EXPECT_EQ(e.kind(), HarvestLogError::Kind::kNewerSchema);
    EXPECT_THAT(e.what(), HasSubstr("schema version 9"));
    EXPECT_THAT(e.what(), HasSubstr("newer handpick"));
    EXPECT_THAT(e.what(), HasSubstr(File().string()));
  }
}

TEST_F(HarvestLogDbTest, AnotherSqliteFileIsNotTakenForALog) {
  RawSql(File(), "CREATE TABLE recipes (name TEXT)");
  try {
    HarvestLogDb db(File());
    FAIL() << "opened a foreign SQLite file";
  } catch (const HarvestLogError& e) {
    EXPECT_EQ(e.kind(), HarvestLogError::Kind::kNotAHarvestLog);
    EXPECT_THAT(e.what(), HasSubstr("not a handpick harvest log"));
  }
}

TEST_F(HarvestLogDbTest, ADamagedFileGivesAClearErrorNotACrash) {
  std::ofstream(File()) << std::string(8192, 'x');
  for (const auto mode : {HarvestLogDb::Mode::kReadWrite, HarvestLogDb::Mode::kReadOnly}) {
    try {
      HarvestLogDb db(File(), mode);
      FAIL() << "opened a damaged file";
    } catch (const HarvestLogError& e) {
      EXPECT_EQ(e.kind(), HarvestLogError::Kind::kDamaged);
      EXPECT_THAT(e.what(), HasSubstr("damaged"));
      EXPECT_THAT(e.what(), HasSubstr("move it aside"));
    }
  }
  EXPECT_EQ(std::filesystem::file_size(File()), 8192u) << "the damaged file was changed";
}

TEST_F(HarvestLogDbTest, ReadingAMissingLogSaysWhichFileAndCreatesNothing) {
  try {
    HarvestLogDb db(File(), HarvestLogDb::Mode::kReadOnly);
    FAIL() << "opened a missing file";
  } catch (const HarvestLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not exist"));
  }
  EXPECT_FALSE(std::filesystem::exists(File()));
}

}  // namespace
}  // namespace handpick::harvest_log
