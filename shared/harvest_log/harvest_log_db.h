// The harvest log: one SQLite file (WAL, fsync per commit) with a pick, session and fault table,
// written by the robot server in its state folder and by any `handpick-monitor log --db` from
// the DDS events, read by `handpick-monitor log` and the report. The schema carries a version
// (PRAGMA user_version) and is migrated forward on open; a file from a newer schema, a file that
// is not a harvest log and a damaged one are refused with what to do.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "shared/harvest_log/harvest_log_rows.h"

namespace handpick::harvest_log {

// 2: the target point, the joint goals, the station and the operator of each pick.
inline constexpr int kSchemaVersion = 2;

// Why a log cannot be opened or written: names the file and what to do.
class HarvestLogError : public std::runtime_error {
 public:
  enum class Kind { kNewerSchema, kNotAHarvestLog, kDamaged, kIo };
  HarvestLogError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

using LogRow = std::variant<PickRow, SessionRow, FaultRow>;

// The SQL that takes a log from schema version - 1 to `version` (1 .. kSchemaVersion): what a
// test runs to make a file of an older schema.
std::string_view SchemaStepSql(int version);

// Which rows a query returns; times are the robot's wall clock, µs since the epoch.
struct RowFilter {
  std::optional<std::int64_t> since_us;
  std::optional<std::int64_t> until_us;
  std::string robot_id;  // empty: every robot
};

// What the log keeps: older rows are deleted on each ApplyRetention.
struct Retention {
  double days = 400;                    // a season and then some
  std::uint64_t max_picks = 2'000'000;  // ~ 200 bytes each: a few hundred MB at most
};

class HarvestLogDb {
 public:
  enum class Mode { kReadWrite, kReadOnly };
  // Opens (creating it in kReadWrite) and migrates the schema; throws HarvestLogError.
  explicit HarvestLogDb(const std::filesystem::path& path, Mode mode = Mode::kReadWrite);
  ~HarvestLogDb();
  HarvestLogDb(const HarvestLogDb&) = delete;
  HarvestLogDb& operator=(const HarvestLogDb&) = delete;

  // Writes `rows` in one transaction (durable when it returns). A pick or fault already in the
  // log (the same robot, session, number and start; or robot, seq and time) is kept once; a
  // session row replaces the previous one of that session.
  void Write(std::span<const LogRow> rows);
  // Deletes what `retention` no longer keeps; returns the rows deleted.
  std::uint64_t ApplyRetention(const Retention& retention, std::int64_t now_us);

  std::vector<PickRow> Picks(const RowFilter& filter) const;
  std::vector<SessionRow> Sessions(const RowFilter& filter) const;
  std::vector<FaultRow> Faults(const RowFilter& filter) const;
  // SQLite's integrity check: "ok" or its findings.
  std::string IntegrityCheck() const;

  const std::filesystem::path& path() const { return path_; }

 private:
  void Exec(const char* sql) const;
  [[noreturn]] void Fail(const std::string& doing) const;
  [[noreturn]] void Fail(const std::string& doing, int code, const std::string& why) const;
  [[noreturn]] void RollBackAndFail(const std::string& doing) const;
  void CheckAndMigrate(Mode mode);

  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

}  // namespace handpick::harvest_log
