// The crash-safe pick journal under kills at many instants: robot_server on handpick-virtual-bus
// runs a pick and is SIGKILLed a few milliseconds before, at or after one of its phase changes
// (timed by a calibration pick), then restarts on the same servos and state directory. After
// each kill the journal must hold a whole record of that pick in the phase the robot had shown
// before the kill, or the next one: the write is off the control loop, but a phase takes effect
// only once its record is written (write-ahead), so the journal never trails what the arm did
// and at most holds the next phase, recorded and not yet begun. The restarted robot must report
// exactly what the journal holds: the interrupted pick in its phase, or no pick when the
// journal says it ended.
//
// CI runs five kill points (kCiKillPoints); HANDPICK_JOURNAL_SWEEP=full (the bench test
// faults_journal_kill_sweep) runs every phase change of a pick, its end included, at eight
// offsets.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "robot_server/server/pick_journal.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/wire/wire_enum_names.h"
#include "tests/faults/fault_rig.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"

namespace handpick::fault_testing {
namespace {

void SleepUntilWall(std::int64_t wall_us) {
  const std::int64_t left = wall_us - dds::WallClockMicros();
  if (left > 0) std::this_thread::sleep_for(std::chrono::microseconds(left));
}

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using robot::HarvestPhase;
using robot::PickRecord;
using system_testing::RobotObserver;

// Short tool steps, so a pick's eight phase changes come in about two seconds; reply timeouts
// for an emulator on loaded CI cores.
constexpr const char* kKillRobotConfig = R"pb(
  control { status_rate_hz: 10 }
  motion { default_speed_scale: 1 }
  harvest { cut_ms: 120 tool_settle_ms: 60 }
  servo_bus { reply_timeout_margin_us: 50000 max_consecutive_failures: 25 }
)pb";

constexpr handpick_HarvestPhase kChanges[] = {handpick_PHASE_GRIP,           handpick_PHASE_CUT,
                                              handpick_PHASE_TWIST,          handpick_PHASE_RETREAT,
                                              handpick_PHASE_MOVE_TO_BASKET, handpick_PHASE_RELEASE,
                                              handpick_PHASE_RETURN,         handpick_PHASE_IDLE};

// A kill `offset_ms` from the instant the pick changes to `phase` (PHASE_IDLE: its end), as a
// calibration pick timed it; a negative offset kills just before the change. The pick's start
// (GRIP) cannot be foreseen: it is killed that long after its status arrives.
struct KillPoint {
  handpick_HarvestPhase phase;
  int offset_ms;
};

// Offsets around a change: the loop runs at 100 Hz, so ±5 ms spans the cycle of the change,
// and the write (temp file, fsync, rename, fsync) lands somewhere in the first milliseconds.
constexpr int kOffsetsMs[] = {-5, -2, -1, 0, 1, 2, 5, 15};
constexpr int kStartDelaysMs[] = {0, 1, 3, 8};
// CI: the start, a tool step, the moves and the end, at offsets before, at and after.
constexpr KillPoint kCiKillPoints[] = {{handpick_PHASE_GRIP, 0},
                                       {handpick_PHASE_CUT, -1},
                                       {handpick_PHASE_RETREAT, 0},
                                       {handpick_PHASE_MOVE_TO_BASKET, 1},
                                       {handpick_PHASE_IDLE, 2}};

std::vector<KillPoint> KillPoints() {
  const char* sweep = std::getenv("HANDPICK_JOURNAL_SWEEP");
  if (sweep == nullptr || std::string(sweep) != "full") {
    return {std::begin(kCiKillPoints), std::end(kCiKillPoints)};
  }
  std::vector<KillPoint> points;
  for (const int delay : kStartDelaysMs) points.push_back({handpick_PHASE_GRIP, delay});
  for (const handpick_HarvestPhase phase : kChanges) {
    if (phase == handpick_PHASE_GRIP) continue;
    for (const int offset : kOffsetsMs) points.push_back({phase, offset});
  }
  return points;
}

std::string FileText(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  return line;
}

std::string PhaseName(int phase) {
  return std::string(wire::HarvestPhaseName(static_cast<handpick_HarvestPhase>(phase)));
}

class JournalKillRig {
 public:
  JournalKillRig()
      : domain_(TestDomain(3)),
        dir_(system_testing::TestDirectory()),
        link_(dir_ / "journal.tty"),
        state_dir_(dir_ / "journal-state"),
        bus_(StartControlledBus(link_, dir_ / "journal.sock")),
        observer_(domain_) {
    StartRobot();
    // Targets keep the operator link up; its harvest gesture is never made, so the test's
    // CMD_PICK starts every pick.
    station_ = system_testing::StartStation(
        domain_, kRobotId,
        {"--fruits", "3", "--auto-start", "--duration", "600", "--config",
         system_testing::NoPickStationConfigFile().string()});
    // Its start-up (picking-ready, tracking on) is over before the test sends commands.
    tracking_ = observer_
                    .WaitForStatus(
                        kRobotId, [](const auto& s) { return s.tracking_on; }, 90s)
                    .has_value();
  }
  ~JournalKillRig() {
    if (station_) system_testing::Stop(*station_, 10s);
    if (robot_) system_testing::Stop(*robot_, 15s);
    system_testing::Stop(*bus_, 5s);
  }

  bool tracking() const { return tracking_; }
  RobotObserver& observer() { return observer_; }
  // The robot's journal, read as robot_server reads it.
  const robot::PickJournal& journal() const { return journal_; }
  static constexpr const char* kRobotId = "flt-journal";

  void StartRobot() {
    started_us_ = dds::WallClockMicros();
    robot_ = system_testing::StartRobot(
        domain_, kRobotId,
        {"--hardware", "dynamixel:" + link_.string(), "--config",
         system_testing::WriteTestFile("journal-robot.pbtxt", kKillRobotConfig).string(),
         "--state-dir", state_dir_.string()});
  }
  std::int64_t started_us() const { return started_us_; }

  void Kill() {
    robot_->Signal(SIGKILL);
    ASSERT_EQ(robot_->WaitForExit(10s), 128 + SIGKILL);
  }

  // Fault reset (when latched), tracking off (a pick starts only with the arm at rest),
  // picking-ready at rest, re-arm (when asked), then CMD_PICK; true once the pick's first phase
  // shows. A new sender per robot process: its volatile commands would miss a reader matched
  // after the write.
  ::testing::AssertionResult StartPick(std::int64_t* started_us) {
    if (!observer_.WaitForStatus(
            kRobotId, [](const auto& s) { return s.operator_link == handpick_LINK_OK; }, 30s)) {
      return ::testing::AssertionFailure() << "the operator link never came up";
    }
    // The old sender goes first: deleting a participant lingers (up to 1 s) for acks its dead
    // robot will never send, which must not fall between a phase change and its kill.
    sender_.reset();
    sender_ = std::make_unique<CommandSender>(domain_, kRobotId);
    CommandSender& sender = *sender_;
    if (!sender.WaitForRobot(10s)) return ::testing::AssertionFailure() << "no command reader";
    const auto latest = [&] { return *observer_.LatestStatus(kRobotId); };
    auto result = ::testing::AssertionSuccess();
    if (latest().fault_latched) {
      result =
          Command(sender, handpick_CMD_FAULT_RESET, [](const auto& s) { return !s.fault_latched; });
    }
    if (result && latest().tracking_on) {
      result =
          Command(sender, handpick_CMD_TRACKING_OFF, [](const auto& s) { return !s.tracking_on; });
    }
    if (result) {
      result = Command(sender, handpick_CMD_PICKING_READY_MODE, [](const auto& s) {
        return s.mode == handpick_MODE_PICKING_READY && !s.arm_moving;
      });
    }
    if (result && latest().rearm_required) {
      result = Command(sender, handpick_CMD_REARM, [](const auto& s) { return !s.rearm_required; });
    }
    if (!result) return result;
    handpick_RobotStatus first_phase{};
    result = Command(
        sender, handpick_CMD_PICK,
        [](const auto& s) { return s.harvest_phase != handpick_PHASE_IDLE; }, &first_phase);
    *started_us = first_phase.time_us;
    return result;
  }

 private:
  // Sends `kind` and waits for a status showing it `applied` (kept in `seen` when given).
  ::testing::AssertionResult Command(CommandSender& sender, handpick_CommandKind kind,
                                     const RobotObserver::StatusTest& applied,
                                     handpick_RobotStatus* seen_status = nullptr) {
    const std::int64_t sent_us = dds::WallClockMicros();
    if (!sender.Send(kind)) return ::testing::AssertionFailure() << "command write failed";
    const auto seen = observer_.WaitForStatus(
        kRobotId, [&](const auto& s) { return s.time_us >= sent_us && applied(s); }, 30s);
    if (!seen) {
      return ::testing::AssertionFailure()
             << "command " << kind << " had no effect within 30 s (faults: " << FaultTexts(sent_us)
             << ")";
    }
    if (seen_status != nullptr) *seen_status = *seen;
    return ::testing::AssertionSuccess();
  }
  std::string FaultTexts(std::int64_t since_us) const {
    std::string texts;
    for (const auto& f : observer_.Faults(kRobotId, since_us)) {
      texts += std::string(dds::TextOf(f.text)) + "; ";
    }
    return texts;
  }

  std::uint32_t domain_;
  std::filesystem::path dir_;
  std::filesystem::path link_;
  std::filesystem::path state_dir_;
  robot::PickJournal journal_{state_dir_, kRobotId};
  std::unique_ptr<ChildProcess> bus_;
  RobotObserver observer_;
  std::unique_ptr<ChildProcess> robot_;
  std::unique_ptr<ChildProcess> station_;
  std::unique_ptr<CommandSender> sender_;
  std::int64_t started_us_ = 0;
  bool tracking_ = false;
};

// The newest phase the status showed before `until_us`, in the pick that began at `pick_us`.
int LastShownPhase(const RobotObserver& observer, std::int64_t pick_us, std::int64_t until_us,
                   bool* ended) {
  int phase = handpick_PHASE_IDLE;
  *ended = false;
  for (const handpick_RobotStatus& s : observer.Statuses(JournalKillRig::kRobotId)) {
    if (s.time_us < pick_us || s.time_us > until_us) continue;
    if (s.harvest_phase == handpick_PHASE_IDLE && phase != handpick_PHASE_IDLE) *ended = true;
    if (s.harvest_phase != handpick_PHASE_IDLE) phase = s.harvest_phase;
  }
  return phase;
}

TEST(JournalKillTest, AKillAtAnyInstantOfAPhaseChangeLosesNoPhase) {
  JournalKillRig rig;
  ASSERT_TRUE(rig.tracking()) << "the station never switched tracking on";
  RobotObserver& observer = rig.observer();
  // Calibration: one whole pick, for when each phase begins after its start.
  std::map<int, std::int64_t> change_after_us;
  {
    std::int64_t pick_us = 0;
    ASSERT_TRUE(rig.StartPick(&pick_us));
    const auto end = observer.WaitForStatusSince(
        JournalKillRig::kRobotId, pick_us,
        [](const auto& s) { return s.harvest_phase == handpick_PHASE_IDLE; }, 30s);
    ASSERT_TRUE(end.has_value()) << "the calibration pick never ended";
    for (const handpick_RobotStatus& s : observer.Statuses(JournalKillRig::kRobotId)) {
      if (s.time_us >= pick_us && s.time_us <= end->time_us) {
        change_after_us.try_emplace(s.harvest_phase, s.time_us - pick_us);
      }
    }
    std::cout << "[calibration] phase changes after the pick's start (ms):";
    for (const auto& [phase, after_us] : change_after_us) {
      std::cout << " " << PhaseName(phase) << " " << static_cast<double>(after_us) / 1000;
    }
    std::cout << std::endl;
    ASSERT_EQ(change_after_us.size(), std::size(kChanges)) << "a phase of the pick was not seen";
  }

  std::map<std::string, int> outcomes;  // "shown phase -> journal phase" → kills
  const std::vector<KillPoint> points = KillPoints();
  for (const KillPoint& point : points) {
    SCOPED_TRACE("kill " + std::to_string(point.offset_ms) + " ms from " + PhaseName(point.phase));
    std::int64_t pick_us = 0;
    ASSERT_TRUE(rig.StartPick(&pick_us));
    const std::int64_t change_us = point.phase == handpick_PHASE_GRIP
                                       ? dds::WallClockMicros()
                                       : pick_us + change_after_us[point.phase];
    SleepUntilWall(change_us + point.offset_ms * 1000);
    const std::int64_t kill_us = dds::WallClockMicros();
    rig.Kill();

    // The file as the kill left it (a SIGKILL loses nothing the kernel accepted).
    bool ended = false;
    const int shown = LastShownPhase(observer, pick_us, kill_us, &ended);
    ASSERT_NE(shown, handpick_PHASE_IDLE) << "no phase of the pick was seen";
    // Read as the restarted robot reads it: no file is no pick (the first pick's first write
    // may not have landed), a file that does not parse is a torn write.
    PickRecord record;
    const robot::JournalRead read = rig.journal().Read(&record);
    const std::string line =
        read == robot::JournalRead::kNone ? "(no journal)" : FileText(rig.journal().path());
    ASSERT_NE(read, robot::JournalRead::kUnreadable)
        << "the journal is not a whole record after the kill: '" << line << "'";
    const int journaled = static_cast<int>(record.phase);
    const std::string outcome =
        (ended ? std::string("end") : PhaseName(shown)) + " -> " + PhaseName(journaled);
    ++outcomes[outcome];
    std::cout << "[kill] " << static_cast<double>(kill_us - change_us) / 1000 << " ms from "
              << PhaseName(point.phase) << ": status " << (ended ? "end" : PhaseName(shown))
              << ", journal " << line << std::endl;
    if (ended) {
      // The pick ended: the journal says so, or still holds its last phase.
      EXPECT_TRUE(!record.in_progress() || record.phase == HarvestPhase::kReturn) << line;
    } else {
      // The shown phase, or the next one recorded but not yet begun (or its status not yet
      // delivered when the kill came): never one the arm had left.
      EXPECT_GE(journaled, shown) << "the journal trails the arm: " << line;
      EXPECT_LE(journaled, shown + 1) << "the journal is ahead by more than one phase: " << line;
    }

    // The restarted robot reports what the journal holds, no more and no less.
    rig.StartRobot();
    ASSERT_TRUE(observer.WaitForJointStates(JournalKillRig::kRobotId, rig.started_us(), 1, 30s))
        << "the restarted robot published no joint state";
    if (record.in_progress()) {
      const auto reported = observer.WaitForHarvestEvent(
          JournalKillRig::kRobotId,
          [&](const handpick_HarvestEvent& e) {
            return e.time_us >= rig.started_us() && e.outcome == handpick_OUTCOME_INTERRUPTED;
          },
          10s);
      ASSERT_TRUE(reported.has_value()) << "the interrupted pick was not reported: " << line;
      EXPECT_EQ(reported->pick_number, record.pick_number);
      EXPECT_EQ(static_cast<int>(reported->phase), journaled)
          << "reported " << PhaseName(reported->phase) << ", journal " << line;
      ASSERT_TRUE(observer.WaitForFault(
          JournalKillRig::kRobotId, rig.started_us(),
          [](const handpick_Fault& f) { return f.code == handpick_FAULT_PICK_INTERRUPTED; }, 10s))
          << "no FAULT_PICK_INTERRUPTED";
    } else {
      // The report is published before the first control cycle: by the first status it is out.
      ASSERT_TRUE(observer.WaitForStatus(
          JournalKillRig::kRobotId, [&](const auto& s) { return s.time_us >= rig.started_us(); },
          10s));
      std::this_thread::sleep_for(300ms);
      for (const handpick_Fault& f : observer.Faults(JournalKillRig::kRobotId, rig.started_us())) {
        EXPECT_NE(f.code, handpick_FAULT_PICK_INTERRUPTED)
            << "a pick the journal closed was reported: " << dds::TextOf(f.text);
      }
    }
  }
  std::cout << "[figure] " << points.size() << " kills, status phase -> journal phase:";
  for (const auto& [outcome, count] : outcomes) std::cout << " " << outcome << " ×" << count << ";";
  std::cout << std::endl;
}

}  // namespace
}  // namespace handpick::fault_testing
