#include "tests/operator_station/monitor/synthetic_harvest_day.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <random>

#include "shared/harvest_log/harvest_log_db.h"

namespace handpick::testing {
namespace {

using harvest_log::FaultRow;
using harvest_log::LogRow;
using harvest_log::PickRow;
using harvest_log::SessionRow;

constexpr double kSessionS = 3600;
constexpr double kBreakS = 600;
constexpr std::array<const char*, 4> kFailureReasons = {
    "the gripper closed on nothing", "the stalk was not cut in time", "stopped by the operator",
    "the target left the workspace"};
// Typical phase times of a pick (grip, cut, twist, retreat, to basket, release, return), ms.
constexpr std::array<double, harvest_log::kPhaseCount> kPhaseMs = {900,  1500, 700, 800,
                                                                   2200, 400,  2500};

template <std::size_t N>
void Set(std::array<char, N>& out, const std::string& text) {
  out.fill('\0');
  std::memcpy(out.data(), text.data(), std::min(text.size(), N - 1));
}

class DayWriter {
 public:
  DayWriter(harvest_log::HarvestLogDb& db, std::uint32_t seed) : db_(db), random_(seed) {}

  void Robot(const std::string& robot, const SyntheticDay& day, SyntheticDayCounts& counts) {
    const std::int64_t end_us = day.start_us + static_cast<std::int64_t>(day.hours * 3600e6);
    std::int64_t session_start = day.start_us + Us(Uniform(0, 300));
    std::uint64_t session_id = 0x5e55'0000'0000'0000ULL + random_() % 0xffff'ffff;
    std::uint32_t pick_number = 0;
    while (session_start < end_us) {
      const std::int64_t session_end =
          std::min(end_us, session_start + Us(kSessionS * Uniform(0.7, 1.2)));
      Session(robot, ++session_id, session_start, session_end, pick_number, counts);
      session_start = session_end + Us(kBreakS * Uniform(0.5, 1.5));
    }
    Flush();
  }

 private:
  void Session(const std::string& robot, std::uint64_t session_id, std::int64_t start_us,
               std::int64_t end_us, std::uint32_t& pick_number, SyntheticDayCounts& counts) {
    SessionRow session;
    Set(session.robot_id, robot);
    session.session_id = session_id;
    session.start_us = start_us;
    std::int64_t now = start_us;
    while (true) {
      const double targeting_s = std::lognormal_distribution<double>(std::log(6.0), 0.5)(random_);
      const std::int64_t pick_start = now + Us(targeting_s);
      PickRow pick = Pick(robot, session_id, ++pick_number, pick_start);
      if (pick.end_us > end_us) break;
      session.tracking_s += targeting_s;
      session.picking_s += static_cast<double>(pick.end_us - pick.start_us) / 1e6;
      ++(std::string(pick.outcome.data()) == "OUTCOME_COMPLETED" ? session.picks : session.aborted);
      if (Uniform(0, 1) < 0.01) {
        rows_.push_back(Fault(robot, session_id, pick));
        ++session.faults;
        ++pick.faults;
        ++counts.faults;
      }
      rows_.push_back(pick);
      ++counts.picks;
      now = pick.end_us;
      if (rows_.size() >= 500) Flush();
    }
    session.end_us = now;
    session.targets_rejected = static_cast<std::uint64_t>(Uniform(0, 40));
    session.targets_late = session.targets_rejected / 3;
    session.longest_link_gap_ms = Uniform(20, 400);
    rows_.push_back(session);
    ++counts.sessions;
  }

  PickRow Pick(const std::string& robot, std::uint64_t session_id, std::uint32_t number,
               std::int64_t start_us) {
    PickRow p;
    Set(p.robot_id, robot);
    Set(p.station_id, "laptop-" + robot);
    Set(p.operator_name, robot == "arm1" ? "Ana" : "Ben");
    p.session_id = session_id;
    p.pick_number = number;
    p.start_us = start_us;
    const bool completed = Uniform(0, 1) < 0.87;
    const std::size_t phases_run =
        completed ? harvest_log::kPhaseCount : static_cast<std::size_t>(Uniform(1, 4));
    double total_ms = 0;
    for (std::size_t i = 0; i < phases_run; ++i) {
      p.phase_ms[i] = kPhaseMs[i] * Uniform(0.8, 1.3);
      total_ms += p.phase_ms[i];
    }
    p.end_us = start_us + static_cast<std::int64_t>(total_ms * 1e3);
    Set(p.outcome, completed             ? "OUTCOME_COMPLETED"
                   : Uniform(0, 1) < 0.7 ? "OUTCOME_ABORTED"
                                         : "OUTCOME_TIMEOUT");
    if (!completed) Set(p.reason, kFailureReasons[random_() % kFailureReasons.size()]);
    p.cutter_on_ms = p.phase_ms[1];
    const double hours_in = static_cast<double>(start_us % 86'400'000'000) / 3600e6;
    for (std::size_t s = 0; s < harvest_log::kServoCount; ++s) {
      p.peak_load[s] = Uniform(0.1, 0.6);
      p.peak_temperature_c[s] = 30 + 1.2 * hours_in + 2.0 * static_cast<double>(s) + Uniform(0, 2);
    }
    p.joints_known = true;
    p.joint_goals_rad = {Uniform(-1, 1), Uniform(0.2, 1.2), Uniform(-1.5, -0.3),
                         Uniform(-0.5, 0.5)};
    p.target_known = true;
    p.target_m = {Uniform(0.15, 0.35), Uniform(-0.2, 0.2), Uniform(0.05, 0.35)};
    return p;
  }

  FaultRow Fault(const std::string& robot, std::uint64_t session_id, const PickRow& pick) {
    FaultRow f;
    Set(f.robot_id, robot);
    f.session_id = session_id;
    f.seq = ++fault_seq_;
    f.time_us = pick.start_us + 1000;
    Set(f.code, Uniform(0, 1) < 0.5 ? "FAULT_SERVO_TIMEOUT" : "FAULT_SERVO_OVERLOAD");
    Set(f.severity, "SEVERITY_WARNING");
    f.joint = static_cast<std::int16_t>(random_() % 4);
    f.pick_number = pick.pick_number;
    Set(f.text, "synthetic fault");
    return f;
  }

  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random_);
  }
  static std::int64_t Us(double seconds) { return static_cast<std::int64_t>(seconds * 1e6); }
  void Flush() {
    db_.Write(rows_);
    rows_.clear();
  }

  harvest_log::HarvestLogDb& db_;
  std::mt19937 random_;
  std::vector<LogRow> rows_;
  std::uint64_t fault_seq_ = 0;
};

}  // namespace

SyntheticDayCounts WriteSyntheticDay(const std::filesystem::path& path, const SyntheticDay& day) {
  harvest_log::HarvestLogDb db(path);
  SyntheticDayCounts counts;
  std::uint32_t seed = day.seed;
  for (const std::string& robot : day.robots) DayWriter(db, seed++).Robot(robot, day, counts);
  return counts;
}

}  // namespace handpick::testing
