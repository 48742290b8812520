#include "shared/harvest_log/harvest_log_db.h"

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string_view>

namespace handpick::harvest_log {
namespace {

// 'HPLG': tells a harvest log from any other SQLite file.
constexpr int kApplicationId = 0x48504C47;

// Schema steps: kMigrations[v - 1] takes a log from version v - 1 to v.
constexpr const char* kMigrations[] = {
    R"sql(
CREATE TABLE picks (
  id INTEGER PRIMARY KEY,
  robot_id TEXT NOT NULL, session_id INTEGER NOT NULL, pick_number INTEGER NOT NULL,
  start_us INTEGER NOT NULL, end_us INTEGER NOT NULL,
  outcome TEXT NOT NULL, reason TEXT NOT NULL,
  grip_ms REAL NOT NULL, cut_ms REAL NOT NULL, twist_ms REAL NOT NULL, retreat_ms REAL NOT NULL,
  to_basket_ms REAL NOT NULL, release_ms REAL NOT NULL, return_ms REAL NOT NULL,
  cutter_on_ms REAL NOT NULL,
  peak_load TEXT NOT NULL, peak_temperature_c TEXT NOT NULL,  -- JSON arrays, one per servo
  faults INTEGER NOT NULL,
  UNIQUE (robot_id, session_id, pick_number, start_us));
CREATE INDEX picks_by_time ON picks (end_us);
CREATE TABLE sessions (
  robot_id TEXT NOT NULL, session_id INTEGER NOT NULL,
  start_us INTEGER NOT NULL, end_us INTEGER NOT NULL,
  picks INTEGER NOT NULL, aborted INTEGER NOT NULL,
  tracking_s REAL NOT NULL, picking_s REAL NOT NULL,
  targets_rejected INTEGER NOT NULL, targets_late INTEGER NOT NULL,
  longest_link_gap_ms REAL NOT NULL, faults INTEGER NOT NULL,
  PRIMARY KEY (robot_id, session_id));
CREATE TABLE faults (
  id INTEGER PRIMARY KEY,
  robot_id TEXT NOT NULL, session_id INTEGER NOT NULL, seq INTEGER NOT NULL,
  time_us INTEGER NOT NULL, code TEXT NOT NULL, severity TEXT NOT NULL,
  active INTEGER NOT NULL, joint INTEGER NOT NULL, pick_number INTEGER NOT NULL,
  text TEXT NOT NULL,
  UNIQUE (robot_id, seq, time_us));
CREATE INDEX faults_by_time ON faults (time_us);
)sql",
    // NULL where the log does not know them (a version-1 row, a pick whose start it missed).
    R"sql(
ALTER TABLE picks ADD COLUMN joint_goals_rad TEXT;  -- JSON array: waist, shoulder, elbow, wrist
ALTER TABLE picks ADD COLUMN target_x_m REAL;
ALTER TABLE picks ADD COLUMN target_y_m REAL;
ALTER TABLE picks ADD COLUMN target_z_m REAL;
ALTER TABLE picks ADD COLUMN station_id TEXT NOT NULL DEFAULT '';
ALTER TABLE picks ADD COLUMN operator_name TEXT NOT NULL DEFAULT '';
)sql",
};
static_assert(static_cast<int>(std::size(kMigrations)) == kSchemaVersion);

constexpr std::string_view kPhaseColumns[kPhaseCount] = {
    "grip_ms", "cut_ms", "twist_ms", "retreat_ms", "to_basket_ms", "release_ms", "return_ms"};

template <std::size_t N>
void CopyText(std::array<char, N>& out, const unsigned char* text) {
  out.fill('\0');
  if (text == nullptr) return;
  std::strncpy(out.data(), reinterpret_cast<const char*>(text), N - 1);
}

template <std::size_t N>
std::string JsonArray(const std::array<double, N>& values) {
  return nlohmann::json(values).dump();
}

template <std::size_t N>
void ParseJsonArray(const unsigned char* text, std::array<double, N>& out) {
  out.fill(0);
  if (text == nullptr) return;
  const auto parsed = nlohmann::json::parse(reinterpret_cast<const char*>(text), nullptr, false);
  if (!parsed.is_array()) return;
  for (std::size_t i = 0; i < std::min(N, parsed.size()); ++i) {
    if (parsed[i].is_number()) out[i] = parsed[i].get<double>();
  }
}

// One prepared statement; columns and parameters are 1-based for binding, 0-based for reading
// (as in SQLite).
class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr) !=
        SQLITE_OK) {
      throw std::runtime_error(sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& Bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& BindNull(int i) {
    sqlite3_bind_null(stmt_, i);
    return *this;
  }
  Statement& Bind(int i, std::string_view v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  // True while there is a row; throws on an error.
  bool IsNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(sqlite3_errmsg(db_));
  }
  void Reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::int64_t Int(int column) const { return sqlite3_column_int64(stmt_, column); }
  double Real(int column) const { return sqlite3_column_double(stmt_, column); }
  const unsigned char* Text(int column) const { return sqlite3_column_text(stmt_, column); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// " WHERE <time> >= ? AND <time> <= ? AND robot_id = ?" for the filter's parts, and binds them.
struct Where {
  std::string sql;
  std::vector<std::variant<std::int64_t, std::string>> values;

  Where(const RowFilter& filter, std::string_view time_column) {
    const auto add = [this](const std::string& clause) {
      sql += sql.empty() ? " WHERE " : " AND ";
      sql += clause;
    };
    if (filter.since_us) {
      add(std::string(time_column) + " >= ?");
      values.emplace_back(*filter.since_us);
    }
    if (filter.until_us) {
      add(std::string(time_column) + " <= ?");
      values.emplace_back(*filter.until_us);
    }
    if (!filter.robot_id.empty()) {
      add("robot_id = ?");
      values.emplace_back(filter.robot_id);
    }
  }
  void BindTo(Statement& statement) const {
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::visit([&](const auto& v) { statement.Bind(static_cast<int>(i + 1), v); }, values[i]);
    }
  }
};

constexpr const char* kInsertPick =
    "INSERT OR IGNORE INTO picks (robot_id, session_id, pick_number, start_us, end_us, outcome, "
    "reason, grip_ms, cut_ms, twist_ms, retreat_ms, to_basket_ms, release_ms, return_ms, "
    "cutter_on_ms, peak_load, peak_temperature_c, faults, joint_goals_rad, target_x_m, "
    "target_y_m, target_z_m, station_id, operator_name) "
    "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)";
constexpr const char* kUpsertSession =
    "INSERT OR REPLACE INTO sessions (robot_id, session_id, start_us, end_us, picks, aborted, "
    "tracking_s, picking_s, targets_rejected, targets_late, longest_link_gap_ms, faults) "
    "VALUES (?,?,?,?,?,?,?,?,?,?,?,?)";
constexpr const char* kInsertFault =
    "INSERT OR IGNORE INTO faults (robot_id, session_id, seq, time_us, code, severity, active, "
    "joint, pick_number, text) VALUES (?,?,?,?,?,?,?,?,?,?)";

void BindPick(Statement& s, const PickRow& p) {
  s.Bind(1, View(p.robot_id))
      .Bind(2, static_cast<std::int64_t>(p.session_id))
      .Bind(3, static_cast<std::int64_t>(p.pick_number))
      .Bind(4, p.start_us)
      .Bind(5, p.end_us)
      .Bind(6, View(p.outcome))
      .Bind(7, View(p.reason));
  for (std::size_t i = 0; i < kPhaseCount; ++i) s.Bind(static_cast<int>(8 + i), p.phase_ms[i]);
  s.Bind(15, p.cutter_on_ms)
      .Bind(16, JsonArray(p.peak_load))
      .Bind(17, JsonArray(p.peak_temperature_c))
      .Bind(18, static_cast<std::int64_t>(p.faults));
  if (p.joints_known) {
    s.Bind(19, JsonArray(p.joint_goals_rad));
  } else {
    s.BindNull(19);
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (p.target_known) {
      s.Bind(20 + axis, p.target_m[static_cast<std::size_t>(axis)]);
    } else {
      s.BindNull(20 + axis);
    }
  }
  s.Bind(23, View(p.station_id)).Bind(24, View(p.operator_name));
}

void BindSession(Statement& s, const SessionRow& r) {
  s.Bind(1, View(r.robot_id))
      .Bind(2, static_cast<std::int64_t>(r.session_id))
      .Bind(3, r.start_us)
      .Bind(4, r.end_us)
      .Bind(5, static_cast<std::int64_t>(r.picks))
      .Bind(6, static_cast<std::int64_t>(r.aborted))
      .Bind(7, r.tracking_s)
      .Bind(8, r.picking_s)
      .Bind(9, static_cast<std::int64_t>(r.targets_rejected))
      .Bind(10, static_cast<std::int64_t>(r.targets_late))
      .Bind(11, r.longest_link_gap_ms)
      .Bind(12, static_cast<std::int64_t>(r.faults));
}

void BindFault(Statement& s, const FaultRow& f) {
  s.Bind(1, View(f.robot_id))
      .Bind(2, static_cast<std::int64_t>(f.session_id))
      .Bind(3, static_cast<std::int64_t>(f.seq))
      .Bind(4, f.time_us)
      .Bind(5, View(f.code))
      .Bind(6, View(f.severity))
      .Bind(7, std::int64_t{f.active ? 1 : 0})
      .Bind(8, std::int64_t{f.joint})
      .Bind(9, static_cast<std::int64_t>(f.pick_number))
      .Bind(10, View(f.text));
}

}  // namespace

std::string_view SchemaStepSql(int version) {
  return version >= 1 && version <= kSchemaVersion ? kMigrations[version - 1] : "";
}

std::string_view PhaseColumn(std::size_t phase) {
  return phase < kPhaseCount ? kPhaseColumns[phase] : std::string_view();
}

HarvestLogDb::HarvestLogDb(const std::filesystem::path& path, Mode mode) : path_(path) {
  if (mode == Mode::kReadOnly && !std::filesystem::exists(path)) {
    throw HarvestLogError(HarvestLogError::Kind::kIo,
                          "harvest log " + path.string() +
                              " does not exist; give the robot's state folder's "
                              "harvest-log-ROBOT.sqlite or one a monitor kept (--db)");
  }
  const int flags =
      mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw HarvestLogError(HarvestLogError::Kind::kIo,
                          "cannot open harvest log " + path.string() + ": " + why +
                              " (check the folder exists and is writable)");
  }
  // A monitor reading while the robot writes waits for the write instead of failing.
  sqlite3_busy_timeout(db_, 5000);
  try {
    CheckAndMigrate(mode);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

HarvestLogDb::~HarvestLogDb() { sqlite3_close(db_); }

void HarvestLogDb::Exec(const char* sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error != nullptr ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw std::runtime_error(why);
  }
}

void HarvestLogDb::Fail(const std::string& doing) const {
  Fail(doing, sqlite3_errcode(db_), sqlite3_errmsg(db_));
}

void HarvestLogDb::RollBackAndFail(const std::string& doing) const {
  // The error first: the ROLLBACK succeeds and would leave "not an error" as the message.
  const int code = sqlite3_errcode(db_);
  const std::string why = sqlite3_errmsg(db_);
  sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  Fail(doing, code, why);
}

void HarvestLogDb::Fail(const std::string& doing, int code, const std::string& why) const {
  if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB) {
    throw HarvestLogError(HarvestLogError::Kind::kDamaged,
                          "harvest log " + path_.string() + " is damaged or not SQLite (" + why +
                              ") while " + doing +
                              "; move it aside: the robot starts a new one, nothing is lost");
  }
  throw HarvestLogError(HarvestLogError::Kind::kIo,
                        "harvest log " + path_.string() + ": " + why + " while " + doing);
}

void HarvestLogDb::CheckAndMigrate(Mode mode) {
  int version = 0;
  int application = 0;
  int tables = 0;
  try {
    Statement v(db_, "PRAGMA user_version");
    if (v.Step()) version = static_cast<int>(v.Int(0));
    Statement a(db_, "PRAGMA application_id");
    if (a.Step()) application = static_cast<int>(a.Int(0));
    Statement t(db_, "SELECT count(*) FROM sqlite_master");
    if (t.Step()) tables = static_cast<int>(t.Int(0));
  } catch (const std::runtime_error&) {
    Fail("reading its schema version");
  }
  if (tables > 0 && application != kApplicationId) {
    throw HarvestLogError(HarvestLogError::Kind::kNotAHarvestLog,
                          path_.string() +
                              " is an SQLite file but not a handpick harvest log; give another "
                              "file (a new name creates a log)");
  }
  if (version > kSchemaVersion) {
    throw HarvestLogError(HarvestLogError::Kind::kNewerSchema,
                          "harvest log " + path_.string() + " has schema version " +
                              std::to_string(version) + ", newer than this build reads (" +
                              std::to_string(kSchemaVersion) +
                              "); use a newer handpick to read it, or another file");
  }
  if (mode == Mode::kReadOnly) {
    if (version == 0 && tables == 0) {
      throw HarvestLogError(HarvestLogError::Kind::kIo,
                            "harvest log " + path_.string() +
                                " is empty: it was created but nothing was ever written to it");
    }
    if (version < kSchemaVersion) {
      throw HarvestLogError(HarvestLogError::Kind::kNewerSchema,
                            "harvest log " + path_.string() + " has the older schema version " +
                                std::to_string(version) +
                                "; open it once for writing (robot_server or handpick-monitor "
                                "log --db) to migrate it");
    }
    return;
  }
  try {
    // WAL: a reader never blocks the writer; FULL: each commit is on disk when it returns, so a
    // power cut loses at most what was not committed yet.
    Exec("PRAGMA journal_mode=WAL");
    Exec("PRAGMA synchronous=FULL");
    if (version == kSchemaVersion) return;
    // Every step in one transaction: a kill mid-way leaves the file as it was.
    Exec("BEGIN IMMEDIATE");
    for (int next = version + 1; next <= kSchemaVersion; ++next) Exec(kMigrations[next - 1]);
    Exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
    Exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
    Exec("COMMIT");
  } catch (const std::runtime_error&) {
    RollBackAndFail("creating or migrating its schema");
  }
}

void HarvestLogDb::Write(std::span<const LogRow> rows) {
  try {
    Exec("BEGIN IMMEDIATE");
    Statement pick(db_, kInsertPick);
    Statement session(db_, kUpsertSession);
    Statement fault(db_, kInsertFault);
    for (const LogRow& row : rows) {
      if (const auto* p = std::get_if<PickRow>(&row)) {
        BindPick(pick, *p);
        pick.Step();
        pick.Reset();
      } else if (const auto* s = std::get_if<SessionRow>(&row)) {
        BindSession(session, *s);
        session.Step();
        session.Reset();
      } else if (const auto* f = std::get_if<FaultRow>(&row)) {
        BindFault(fault, *f);
        fault.Step();
        fault.Reset();
      }
    }
    Exec("COMMIT");
  } catch (const std::runtime_error&) {
    RollBackAndFail("writing " + std::to_string(rows.size()) + " rows");
  }
}

std::uint64_t HarvestLogDb::ApplyRetention(const Retention& retention, std::int64_t now_us) {
  const auto oldest_us = now_us - static_cast<std::int64_t>(retention.days * 86'400e6);
  std::uint64_t deleted = 0;
  const auto remove = [&](const char* sql, std::int64_t value) {
    Statement s(db_, sql);
    s.Bind(1, value).Step();
    deleted += static_cast<std::uint64_t>(sqlite3_changes64(db_));
  };
  try {
    Exec("BEGIN IMMEDIATE");
    remove("DELETE FROM picks WHERE end_us < ?", oldest_us);
    remove("DELETE FROM sessions WHERE end_us < ?", oldest_us);
    remove("DELETE FROM faults WHERE time_us < ?", oldest_us);
    remove(
        "DELETE FROM picks WHERE id IN (SELECT id FROM picks ORDER BY end_us DESC "
        "LIMIT -1 OFFSET ?)",
        static_cast<std::int64_t>(retention.max_picks));
    Exec("COMMIT");
  } catch (const std::runtime_error&) {
    RollBackAndFail("deleting rows past the retention");
  }
  return deleted;
}

std::vector<PickRow> HarvestLogDb::Picks(const RowFilter& filter) const {
  std::vector<PickRow> rows;
  const Where where(filter, "end_us");
  try {
    Statement s(db_,
                "SELECT robot_id, session_id, pick_number, start_us, end_us, outcome, reason, "
                "grip_ms, cut_ms, twist_ms, retreat_ms, to_basket_ms, release_ms, return_ms, "
                "cutter_on_ms, peak_load, peak_temperature_c, faults, joint_goals_rad, target_x_m, "
                "target_y_m, target_z_m, station_id, operator_name FROM picks" +
                    where.sql + " ORDER BY end_us, id");
    where.BindTo(s);
    while (s.Step()) {
      PickRow& p = rows.emplace_back();
      CopyText(p.robot_id, s.Text(0));
      p.session_id = static_cast<std::uint64_t>(s.Int(1));
      p.pick_number = static_cast<std::uint32_t>(s.Int(2));
      p.start_us = s.Int(3);
      p.end_us = s.Int(4);
      CopyText(p.outcome, s.Text(5));
      CopyText(p.reason, s.Text(6));
      for (std::size_t i = 0; i < kPhaseCount; ++i) p.phase_ms[i] = s.Real(static_cast<int>(7 + i));
      p.cutter_on_ms = s.Real(14);
      ParseJsonArray(s.Text(15), p.peak_load);
      ParseJsonArray(s.Text(16), p.peak_temperature_c);
      p.faults = static_cast<std::uint32_t>(s.Int(17));
      p.joints_known = !s.IsNull(18);
      ParseJsonArray(s.Text(18), p.joint_goals_rad);
      p.target_known = !s.IsNull(19) && !s.IsNull(20) && !s.IsNull(21);
      if (p.target_known) p.target_m = {s.Real(19), s.Real(20), s.Real(21)};
      CopyText(p.station_id, s.Text(22));
      CopyText(p.operator_name, s.Text(23));
    }
  } catch (const std::runtime_error&) {
    Fail("reading picks");
  }
  return rows;
}

std::vector<SessionRow> HarvestLogDb::Sessions(const RowFilter& filter) const {
  std::vector<SessionRow> rows;
  const Where where(filter, "end_us");
  try {
    Statement s(db_,
                "SELECT robot_id, session_id, start_us, end_us, picks, aborted, tracking_s, "
                "picking_s, targets_rejected, targets_late, longest_link_gap_ms, faults FROM "
                "sessions" +
                    where.sql + " ORDER BY start_us");
    where.BindTo(s);
    while (s.Step()) {
      SessionRow& r = rows.emplace_back();
      CopyText(r.robot_id, s.Text(0));
      r.session_id = static_cast<std::uint64_t>(s.Int(1));
      r.start_us = s.Int(2);
      r.end_us = s.Int(3);
      r.picks = static_cast<std::uint32_t>(s.Int(4));
      r.aborted = static_cast<std::uint32_t>(s.Int(5));
      r.tracking_s = s.Real(6);
      r.picking_s = s.Real(7);
      r.targets_rejected = static_cast<std::uint64_t>(s.Int(8));
      r.targets_late = static_cast<std::uint64_t>(s.Int(9));
      r.longest_link_gap_ms = s.Real(10);
      r.faults = static_cast<std::uint32_t>(s.Int(11));
    }
  } catch (const std::runtime_error&) {
    Fail("reading sessions");
  }
  return rows;
}

std::vector<FaultRow> HarvestLogDb::Faults(const RowFilter& filter) const {
  std::vector<FaultRow> rows;
  const Where where(filter, "time_us");
  try {
    Statement s(db_,
                "SELECT robot_id, session_id, seq, time_us, code, severity, active, joint, "
                "pick_number, text FROM faults" +
                    where.sql + " ORDER BY time_us, id");
    where.BindTo(s);
    while (s.Step()) {
      FaultRow& f = rows.emplace_back();
      CopyText(f.robot_id, s.Text(0));
      f.session_id = static_cast<std::uint64_t>(s.Int(1));
      f.seq = static_cast<std::uint64_t>(s.Int(2));
      f.time_us = s.Int(3);
      CopyText(f.code, s.Text(4));
      CopyText(f.severity, s.Text(5));
      f.active = s.Int(6) != 0;
      f.joint = static_cast<std::int16_t>(s.Int(7));
      f.pick_number = static_cast<std::uint32_t>(s.Int(8));
      CopyText(f.text, s.Text(9));
    }
  } catch (const std::runtime_error&) {
    Fail("reading faults");
  }
  return rows;
}

std::string HarvestLogDb::IntegrityCheck() const {
  std::string findings;
  try {
    Statement s(db_, "PRAGMA integrity_check");
    while (s.Step()) {
      if (!findings.empty()) findings += "; ";
      findings += reinterpret_cast<const char*>(s.Text(0));
    }
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return findings;
}

}  // namespace handpick::harvest_log
