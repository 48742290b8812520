#include "operator_station/monitor/harvest_log_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "operator_station/monitor/believed_samples.h"
#include "operator_station/monitor/monitor_qos.h"
#include "operator_station/monitor/report/local_time.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"
#include "shared/dds/reader.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/wall_clock.h"
#include "shared/harvest_log/harvest_log_builder.h"
#include "shared/harvest_log/harvest_log_db.h"
#include "shared/harvest_log/harvest_log_writer.h"
#include "shared/logging/logging.h"

namespace handpick::monitor {
namespace {

using harvest_log::FaultRow;
using harvest_log::HarvestLogBuilder;
using harvest_log::PickRow;
using harvest_log::SessionRow;
using harvest_log::View;
using namespace std::chrono_literals;

std::string LocalTime(std::int64_t us) { return report::LocalTimeText(us, "%Y-%m-%d %H:%M:%S"); }

nlohmann::json ToJson(const PickRow& p) {
  nlohmann::json phases = nlohmann::json::object();
  for (std::size_t i = 0; i < harvest_log::kPhaseCount; ++i) {
    phases[std::string(harvest_log::PhaseColumn(i))] = p.phase_ms[i];
  }
  return {{"robot_id", View(p.robot_id)},
          {"session_id", p.session_id},
          {"station_id", View(p.station_id)},
          {"operator_name", View(p.operator_name)},
          {"pick_number", p.pick_number},
          {"start_us", p.start_us},
          {"end_us", p.end_us},
          {"outcome", View(p.outcome)},
          {"reason", View(p.reason)},
          {"phases_ms", phases},
          {"cutter_on_ms", p.cutter_on_ms},
          {"peak_load", p.peak_load},
          {"peak_temperature_c", p.peak_temperature_c},
          {"faults", p.faults},
          {"joint_goals_rad", p.joints_known ? nlohmann::json(p.joint_goals_rad) : nullptr},
          {"target_m", p.target_known ? nlohmann::json(p.target_m) : nullptr}};
}

nlohmann::json ToJson(const SessionRow& s) {
  return {{"robot_id", View(s.robot_id)},
          {"session_id", s.session_id},
          {"start_us", s.start_us},
          {"end_us", s.end_us},
          {"picks", s.picks},
          {"aborted", s.aborted},
          {"tracking_s", s.tracking_s},
          {"picking_s", s.picking_s},
          {"targets_rejected", s.targets_rejected},
          {"targets_late", s.targets_late},
          {"longest_link_gap_ms", s.longest_link_gap_ms},
          {"faults", s.faults}};
}

nlohmann::json ToJson(const FaultRow& f) {
  return {
      {"robot_id", View(f.robot_id)}, {"session_id", f.session_id}, {"seq", f.seq},
      {"time_us", f.time_us},         {"code", View(f.code)},       {"severity", View(f.severity)},
      {"active", f.active},           {"joint", f.joint},           {"pick_number", f.pick_number},
      {"text", View(f.text)}};
}

void PrintText(const std::vector<PickRow>& rows, std::ostream& out) {
  out << "ended                robot     pick  outcome              total_s  grip  cut  twist "
         "retreat basket release return  cutter_s  max_temp_c  reason\n";
  for (const PickRow& p : rows) {
    const double max_temp =
        *std::max_element(p.peak_temperature_c.begin(), p.peak_temperature_c.end());
    char line[256];
    std::snprintf(
        line, sizeof line,
        "%s  %-8s %5u  %-19s %8.2f %5.2f %4.2f %5.2f %7.2f %6.2f %7.2f %6.2f  %8.2f  %10.1f  ",
        LocalTime(p.end_us).c_str(), p.robot_id.data(), p.pick_number, p.outcome.data(),
        static_cast<double>(p.end_us - p.start_us) / 1e6, p.phase_ms[0] / 1e3, p.phase_ms[1] / 1e3,
        p.phase_ms[2] / 1e3, p.phase_ms[3] / 1e3, p.phase_ms[4] / 1e3, p.phase_ms[5] / 1e3,
        p.phase_ms[6] / 1e3, p.cutter_on_ms / 1e3, max_temp);
    out << line << View(p.reason) << '\n';
  }
  out << rows.size() << " picks\n";
}

void PrintText(const std::vector<SessionRow>& rows, std::ostream& out) {
  out << "started              ended                robot     session           picks aborted "
         "tracking_s picking_s rejected late longest_gap_ms faults\n";
  for (const SessionRow& s : rows) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s  %s  %-8s %016llx %6u %7u %10.1f %9.1f %8llu %4llu %14.0f %6u\n",
                  LocalTime(s.start_us).c_str(), LocalTime(s.end_us).c_str(), s.robot_id.data(),
                  static_cast<unsigned long long>(s.session_id), s.picks, s.aborted, s.tracking_s,
                  s.picking_s, static_cast<unsigned long long>(s.targets_rejected),
                  static_cast<unsigned long long>(s.targets_late), s.longest_link_gap_ms, s.faults);
    out << line;
  }
  out << rows.size() << " sessions\n";
}

void PrintText(const std::vector<FaultRow>& rows, std::ostream& out) {
  out << "time                 robot     code                      severity          joint pick  "
         "text\n";
  for (const FaultRow& f : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "%s  %-8s %-25s %-16s %6d %4u  %s",
                  LocalTime(f.time_us).c_str(), f.robot_id.data(), f.code.data(), f.severity.data(),
                  f.joint, f.pick_number, f.active ? "" : "(cleared) ");
    out << line << View(f.text) << '\n';
  }
  out << rows.size() << " faults\n";
}

template <typename Row>
void Print(const std::vector<Row>& rows, bool json, std::ostream& out) {
  if (!json) return PrintText(rows, out);
  for (const Row& row : rows) out << ToJson(row).dump() << '\n';
}

// Feeds one robot's builder per robot id, in time order across the four readers (see Apply).
class LogFeed {
 public:
  LogFeed(const dds::Participant& participant, const std::string& robot_id,
          harvest_log::RowSink& sink, const kinematics::ArmModel& arm)
      : sink_(sink),
        arm_(arm),
        believed_(robot_id),
        statuses_(participant, Options<handpick_RobotStatus>(robot_id)),
        joints_(participant, Options<handpick_JointState>(robot_id)),
        harvests_(participant, Options<handpick_HarvestEvent>(robot_id)),
        faults_(participant, Options<handpick_Fault>(robot_id)),
        waitset_(participant) {
    waitset_.AttachData(statuses_.handle(), 1);
    waitset_.AttachData(joints_.handle(), 2);
    waitset_.AttachData(harvests_.handle(), 3);
    waitset_.AttachData(faults_.handle(), 4);
  }

  bool Poll(std::chrono::nanoseconds timeout) {
    const auto woke = waitset_.Wait(timeout);
    if (!woke.ok()) return Fail(woke.status());
    const bool ok = Take(statuses_) && Take(joints_) && Take(harvests_) && Take(faults_);
    believed_.Report();
    if (!ok) return false;
    std::stable_sort(pending_.begin(), pending_.end(), [](const Pending& a, const Pending& b) {
      return TimeOf(a.sample) < TimeOf(b.sample);
    });
    Apply(Clock::now() - kReorderHold);
    return true;
  }

  void Finish() {
    Apply(Clock::time_point::max());
    for (auto& [robot, builder] : builders_) builder->FlushSession();
  }

 private:
  using Sample = std::variant<handpick_RobotStatus, handpick_JointState, handpick_HarvestEvent,
                              handpick_Fault>;
  using Clock = std::chrono::steady_clock;
  struct Pending {
    Sample sample;
    Clock::time_point received;
  };
  // Topics from different writers arrive in no common order, and the joint states come as the
  // watchers' copy from a relay thread (dds::WatchedWriter) while events come directly. A pick's
  // target is the joint goals in effect when it started, so a sample waits until a joint state
  // at least as new has arrived, or at most this long (a robot that stopped publishing them).
  static constexpr Clock::duration kReorderHold = std::chrono::seconds(1);

  // Hands the builders, in time order, every pending sample no newer than its robot's newest
  // joint state, and those received before `released_before` whatever their time.
  void Apply(Clock::time_point released_before) {
    std::vector<Pending> kept;
    for (Pending& p : pending_) {
      const auto newest = newest_joint_state_us_.find(RobotOf(p.sample));
      const bool covered =
          newest != newest_joint_state_us_.end() && TimeOf(p.sample) <= newest->second;
      if (!covered && p.received >= released_before) {
        kept.push_back(std::move(p));
        continue;
      }
      std::visit([this](const auto& s) { BuilderOf(s.robot_id).Add(s); }, p.sample);
    }
    pending_ = std::move(kept);
  }
  static std::string_view RobotOf(const Sample& sample) {
    return std::visit([](const auto& s) { return std::string_view(s.robot_id); }, sample);
  }

  template <class T>
  static dds::ReaderOptions Options(const std::string& robot_id) {
    return {.robot_id = robot_id,
            .max_samples_per_take = 256,
            .qos = MonitorReaderQos(dds::TopicTraits<T>::kRole)};
  }
  static std::int64_t TimeOf(const Sample& sample) {
    return std::visit([](const auto& s) { return static_cast<std::int64_t>(s.time_us); }, sample);
  }
  template <class T>
  bool Take(dds::Reader<T>& reader) {
    const dds::Status status = believed_.TakeBelieved(reader, [this](const T& sample) {
      if constexpr (std::is_same_v<T, handpick_JointState>) {
        const auto newest = newest_joint_state_us_.try_emplace(sample.robot_id, INT64_MIN).first;
        newest->second = std::max(newest->second, static_cast<std::int64_t>(sample.time_us));
      }
      pending_.push_back({sample, Clock::now()});
    });
    return status.ok() || Fail(status);
  }
  HarvestLogBuilder& BuilderOf(const char* robot_id) {
    auto& builder = builders_[robot_id];
    if (!builder) builder = std::make_unique<HarvestLogBuilder>(sink_, arm_);
    return *builder;
  }
  static bool Fail(const dds::Status& status) {
    logging::Get("monitor")->error("{}", status.ToString());
    return false;
  }

  harvest_log::RowSink& sink_;
  kinematics::ArmModel arm_;
  BelievedSamples believed_;
  dds::Reader<handpick_RobotStatus> statuses_;
  dds::Reader<handpick_JointState> joints_;
  dds::Reader<handpick_HarvestEvent> harvests_;
  dds::Reader<handpick_Fault> faults_;
  dds::WaitSet waitset_;
  std::vector<Pending> pending_;  // taken, in time order, not yet given to a builder
  // Per robot, on its clock; found by the samples' robot_id without a copy.
  std::map<std::string, std::int64_t, std::less<>> newest_joint_state_us_;
  std::map<std::string, std::unique_ptr<HarvestLogBuilder>> builders_;
};

int KeepLog(const HarvestLogFlags& flags, const dds::DdsFlags& dds_flags,
            const std::string& robot_filter, const std::function<bool()>& stop_requested,
            std::ostream& out) {
  // Opened here first, so a bad file is an error now rather than a log line of the writer.
  { harvest_log::HarvestLogDb check(flags.db); }
  const auto arm = kinematics::ArmModel::FromConfig(
      config::LoadRobotConfig(flags.robot_config.empty()
                                  ? std::nullopt
                                  : std::optional<std::filesystem::path>(flags.robot_config))
          .arm());
  const dds::Participant participant = dds::MakeParticipant(dds_flags);
  harvest_log::HarvestLogWriter writer(flags.db, harvest_log::Retention{},
                                       [] { return dds::WallClockMicros(); });
  LogFeed feed(participant, robot_filter, writer, arm);
  out << "handpick-monitor: keeping the harvest log " << flags.db << " (Ctrl-C to stop)\n"
      << std::flush;
  int exit_code = app::kExitOk;
  while (!stop_requested()) {
    if (!feed.Poll(200ms)) {
      exit_code = app::kExitFailure;
      break;
    }
  }
  feed.Finish();
  writer.Flush();
  out << "handpick-monitor: " << writer.written() << " rows written, " << writer.dropped()
      << " dropped\n";
  return exit_code;
}

}  // namespace

std::optional<std::int64_t> ParseLogTime(const std::string& text, std::int64_t now_us,
                                         std::string* error) {
  if (text.empty()) return std::nullopt;
  char unit = 0;
  double amount = 0;
  int used = 0;
  if (std::sscanf(text.c_str(), "%lf%c%n", &amount, &unit, &used) == 2 &&
      used == static_cast<int>(text.size()) && amount >= 0) {
    const double seconds_per = unit == 's'   ? 1
                               : unit == 'm' ? 60
                               : unit == 'h' ? 3600
                               : unit == 'd' ? 86400
                                             : 0;
    if (seconds_per > 0) return now_us - static_cast<std::int64_t>(amount * seconds_per * 1e6);
  }
  std::tm local{};
  for (const char* format : {"%Y-%m-%dT%H:%M:%S", "%Y-%m-%dT%H:%M", "%Y-%m-%d"}) {
    local = std::tm{};
    const char* end = strptime(text.c_str(), format, &local);
    if (end != nullptr && *end == '\0') {
      local.tm_isdst = -1;
      return static_cast<std::int64_t>(std::mktime(&local)) * 1'000'000;
    }
  }
  *error = "'" + text +
           "' is not a time: give a span before now (45s, 90m, 2h, 1d) or a local time "
           "(2026-12-18T06:00)";
  return std::nullopt;
}

HarvestLogCommands AddHarvestLogCommands(CLI::App& app, HarvestLogFlags& flags) {
  HarvestLogCommands commands;
  commands.log = app.add_subcommand(
      "log",
      "Keep a harvest log from the DDS events (--db FILE: picks, sessions, faults in SQLite, "
      "as the robot server keeps in its state folder), or read one (picks, sessions, faults)");
  commands.log->add_option("--db", flags.db, "The harvest log file (SQLite)")->required();
  commands.log
      ->add_option("--robot-config", flags.robot_config,
                   "Keeping: the robot's config file, whose arm geometry turns each pick's joint "
                   "goals into its target point (default: the built-in arm)")
      ->check(CLI::ExistingFile);
  commands.log->require_subcommand(0, 1);
  commands.log->fallthrough();
  const auto add_reader = [&](const char* name, const char* what) {
    CLI::App* reader = commands.log->add_subcommand(name, what);
    reader->add_option("--since", flags.since,
                       "From: 45s, 90m, 2h, 1d before now, or a local time 2026-12-18T06:00");
    reader->add_option("--until", flags.until, "Until, in the same forms");
    reader->add_flag("--json", flags.json, "One JSON object per row and line");
    return reader;
  };
  commands.picks =
      add_reader("picks", "Picks: times, outcome and reason, phase durations, cutter time, peaks");
  commands.sessions = add_reader(
      "sessions", "Station sessions: picks, aborted, time tracking and picking, link quality");
  commands.faults = add_reader("faults", "Faults raised and cleared");
  commands.log->footer(
      "Keeping: runs until Ctrl-C; a late start still gets the robot's recent events (their "
      "history), each kept once. Reading: rows by end time (faults by time), oldest first.");
  return commands;
}

int RunHarvestLogCommand(const HarvestLogCommands& commands, const HarvestLogFlags& flags,
                         const dds::DdsFlags& dds_flags, const std::string& robot_filter,
                         const std::function<bool()>& stop_requested, std::ostream& out) {
  try {
    const bool reading =
        commands.picks->parsed() || commands.sessions->parsed() || commands.faults->parsed();
    if (!reading) return KeepLog(flags, dds_flags, robot_filter, stop_requested, out);
    harvest_log::RowFilter filter;
    filter.robot_id = robot_filter;
    std::string error;
    const std::int64_t now_us = dds::WallClockMicros();
    filter.since_us = ParseLogTime(flags.since, now_us, &error);
    if (error.empty()) filter.until_us = ParseLogTime(flags.until, now_us, &error);
    if (!error.empty()) {
      std::cerr << "handpick-monitor log: " << error << '\n';
      return app::kExitUsage;
    }
    const harvest_log::HarvestLogDb db(flags.db, harvest_log::HarvestLogDb::Mode::kReadOnly);
    if (commands.picks->parsed()) Print(db.Picks(filter), flags.json, out);
    if (commands.sessions->parsed()) Print(db.Sessions(filter), flags.json, out);
    if (commands.faults->parsed()) Print(db.Faults(filter), flags.json, out);
    return app::kExitOk;
  } catch (const harvest_log::HarvestLogError& e) {
    std::cerr << "handpick-monitor log: " << e.what() << '\n';
    return app::kExitFailure;
  } catch (const config::ConfigError& e) {
    std::cerr << "handpick-monitor log: --robot-config: " << e.what() << '\n';
    return app::kExitUsage;
  }
}

}  // namespace handpick::monitor
