// Process faults over real processes and DDS: robot_server SIGKILLed mid-pick and restarted on
// the same virtual servo bus (the servos keep their positions), operator_station SIGKILLed (the
// robot goes to its safe state; a newcomer sees its status at once from the transient-local
// history), and a handpick-monitor SIGKILLed (nothing changes). Timing bounds are generous
// safety limits for a loaded 2-core CI.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <iostream>
#include <thread>

#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "tests/support/dds_test_env.h"
#include "tests/faults/fault_rig.h"
#include "tests/system/motion_checks.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"

namespace handpick::fault_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using system_testing::RobotObserver;

constexpr std::int64_t kSecondUs = 1'000'000;
constexpr double kTickRad = 0.0052;  // one AX-12A tick; an MX-28 tick is smaller
constexpr double kHeldRad = 1e-6;
// "At a pose": within a third of a degree, far below the distance the hand moved the arm.
constexpr double kAtPoseRad = 0.006;

void SleepUntilWall(std::int64_t wall_us) {
  const std::int64_t left = wall_us - dds::WallClockMicros();
  if (left > 0) std::this_thread::sleep_for(std::chrono::microseconds(left));
}

// The pick robot: quick picks, a slow enough swing to the basket to be killed in it, and reply
// timeouts for an emulator on loaded CI cores.
const std::string kPickRobotConfig =
    std::string(system_testing::kQuickRobotConfig) +
    "servo_bus { reply_timeout_margin_us: 50000 max_consecutive_failures: 25 }\n";

std::vector<std::string> RobotOnBus(const std::filesystem::path& link,
                                    const std::filesystem::path& state_dir) {
  return {
      "--hardware",  "dynamixel:" + link.string(),
      "--config",    system_testing::WriteTestFile("pick-robot.pbtxt", kPickRobotConfig).string(),
      "--state-dir", state_dir.string()};
}

TEST(ProcessFaultTest, ARobotKilledMidPickRestartsWhereTheServosAreAndReportsThePick) {
  const std::uint32_t domain = TestDomain(0);
  const std::string robot_id = "flt-restart";
  const auto dir = system_testing::TestDirectory();
  const auto link = dir / "restart.tty";
  const auto state_dir = dir / "restart-state";
  auto bus = StartControlledBus(link, dir / "restart.sock");
  VirtualBusControl control(dir / "restart.sock", 10s);
  RobotObserver observer(domain);
  auto robot = system_testing::StartRobot(domain, robot_id, RobotOnBus(link, state_dir));
  auto station = system_testing::StartStation(
      domain, robot_id, {"--fruits", "2", "--auto-start", "--duration", "200"});

  // Kill it on the way to the basket: the arm moves and a fruit is in the gripper.
  const auto in_pick = observer.WaitForStatus(
      robot_id,
      [](const handpick_RobotStatus& s) {
        return s.harvest_phase == handpick_PHASE_MOVE_TO_BASKET;
      },
      150s);
  ASSERT_TRUE(in_pick.has_value()) << "the pick never reached the move to the basket";
  std::this_thread::sleep_for(100ms);
  robot->Signal(SIGKILL);
  const std::int64_t kill_us = dds::WallClockMicros();
  ASSERT_EQ(robot->WaitForExit(10s), 128 + SIGKILL);
  const auto before = observer.JointStates(robot_id, in_pick->time_us, kill_us);
  ASSERT_FALSE(before.empty());
  std::this_thread::sleep_for(300ms);  // the servos finish the last goal they were given
  const std::vector<double> servos_at_restart =
      TicksToJointRad(ParseBusStatus(control.Command("status")), false);

  const std::int64_t restart_us = dds::WallClockMicros();
  robot = system_testing::StartRobot(domain, robot_id, RobotOnBus(link, state_dir));
  const auto fault = observer.WaitForFault(
      robot_id, restart_us,
      [](const handpick_Fault& f) { return f.code == handpick_FAULT_PICK_INTERRUPTED; }, 30s);
  ASSERT_TRUE(fault.has_value()) << "the restarted robot did not report the interrupted pick";
  const std::string text(dds::TextOf(fault->text));
  std::cout << "[figure] interrupted pick reported " << (fault->time_us - restart_us) / 1000
            << " ms after the restart: " << text << std::endl;
  EXPECT_NE(text.find("pick 1 interrupted by restart in phase to basket"), std::string::npos)
      << text;
  ASSERT_TRUE(observer.WaitForJointStates(robot_id, restart_us, 1, 10s));
  const auto interrupted = observer.WaitForHarvestEvent(
      robot_id, [](const auto& e) { return e.outcome == handpick_OUTCOME_INTERRUPTED; }, 10s);
  ASSERT_TRUE(interrupted.has_value()) << "no HarvestEvent with OUTCOME_INTERRUPTED";
  EXPECT_EQ(interrupted->pick_number, 1u);
  EXPECT_EQ(interrupted->phase, handpick_PHASE_MOVE_TO_BASKET);

  // Goals continue from where the servos are: no jump across the restart.
  const auto after = observer.JointStates(robot_id, restart_us);
  ASSERT_FALSE(after.empty());
  const double jump_to_servos = MaxDifference(JointValues(after.front(), true), servos_at_restart);
  const double jump_from_last_goal =
      MaxDifference(JointValues(after.front(), true), JointValues(before.back(), true));
  std::cout << "[figure] restart goal jump: " << jump_to_servos << " rad from the servos, "
            << jump_from_last_goal << " rad from the last goal before the kill ("
            << (kill_us - before.back().time_us) / 1000 << " ms before it)" << std::endl;
  EXPECT_LT(jump_to_servos, 2 * kTickRad);
  // The last published goal is at most one joint-state period (20 ms at 50 Hz) plus the kill's
  // delay older than the last goal written; at ≤ 150°/s that is a few hundredths of a radian.
  const double lag_s = static_cast<double>(kill_us - before.back().time_us) / kSecondUs + 0.03;
  EXPECT_LT(jump_from_last_goal, 2.62 * lag_s + 2 * kTickRad);

  // Safe state until a fault reset, although the station keeps streaming and tapping.
  const auto held_status = observer.WaitForStatus(
      robot_id, [](const auto& s) { return s.mode == handpick_MODE_SAFE_STOP && s.fault_latched; },
      10s);
  ASSERT_TRUE(held_status.has_value()) << "the restarted robot was not in safe stop";
  const std::int64_t hold_from = dds::WallClockMicros();
  SleepUntilWall(hold_from + 3 * kSecondUs);
  const auto held = observer.JointStates(robot_id, hold_from);
  ASSERT_GE(held.size(), 20u);
  EXPECT_LT(MaxDifference(JointValues(held.front(), true), JointValues(held.back(), true)),
            kHeldRad)
      << "the restarted robot moved before a fault reset";
  for (const auto& s : observer.Statuses(robot_id)) {
    if (s.time_us >= held_status->time_us) {
      EXPECT_EQ(s.mode, handpick_MODE_SAFE_STOP) << "status " << s.seq;
    }
  }
  // A second crash before the fault reset: the restarted server reports the pick again (the
  // journal keeps it until the reset), then the reset clears it.
  robot->Signal(SIGKILL);
  ASSERT_EQ(robot->WaitForExit(10s), 128 + SIGKILL);
  const std::int64_t second_restart_us = dds::WallClockMicros();
  robot = system_testing::StartRobot(domain, robot_id, RobotOnBus(link, state_dir));
  const auto again = observer.WaitForFault(
      robot_id, second_restart_us,
      [](const handpick_Fault& f) { return f.code == handpick_FAULT_PICK_INTERRUPTED; }, 30s);
  ASSERT_TRUE(again.has_value()) << "a second crash before the reset forgot the interrupted pick";
  EXPECT_NE(std::string(dds::TextOf(again->text)).find("pick 1 interrupted"), std::string::npos);
  // The reset needs the operator link up: the station keeps streaming meanwhile.
  CommandSender operator_commands(domain, robot_id);
  ASSERT_TRUE(operator_commands.WaitForRobot(10s));
  const std::int64_t reset_us = dds::WallClockMicros();
  ASSERT_TRUE(operator_commands.Send(handpick_CMD_FAULT_RESET));
  const auto reset = observer.WaitForStatus(
      robot_id, [&](const auto& s) { return s.time_us > reset_us && !s.fault_latched; }, 10s);
  ASSERT_TRUE(reset.has_value()) << "the fault reset was not applied";
  std::this_thread::sleep_for(500ms);  // the journal writer's thread writes the record
  std::ifstream journal(state_dir / ("pick-journal-" + robot_id + ".txt"));
  std::string line;
  std::getline(journal, line);
  EXPECT_NE(line.find(" phase 0 "), std::string::npos) << "after the reset: " << line;

  system_testing::Stop(*station, 10s);
  EXPECT_EQ(system_testing::Stop(*robot, 15s), 0);
  system_testing::Stop(*bus, 5s);
}

// Status every 20 s when nothing changes, so only the transient-local history can explain a
// newcomer seeing it within seconds; the safe state is the ready pose.
constexpr const char* kSafeReadyConfig = R"pb(
  control { status_rate_hz: 0.05 }
  motion { default_speed_scale: 1 }
  safety { safe_state: SAFE_READY_POSE safe_state_after_ms: 1000 }
)pb";

TEST(ProcessFaultTest, AKilledStationLeavesTheRobotSafeAndANewcomerSeesItsStatusAtOnce) {
  const std::uint32_t domain = TestDomain(1);
  const std::string robot_id = "flt-station";
  RobotObserver observer(domain);
  auto robot = system_testing::StartRobot(
      domain, robot_id,
      {"--hardware", "sim", "--config",
       system_testing::WriteTestFile("safe-ready.pbtxt", kSafeReadyConfig).string(), "--state-dir",
       (system_testing::TestDirectory() / "station-state").string()});
  auto station = system_testing::StartStation(
      domain, robot_id,
      {"--fruits", "3", "--auto-start", "--duration", "120", "--config",
       system_testing::NoPickStationConfigFile().string()});
  const auto tracking = observer.WaitForStatus(
      robot_id, [](const auto& s) { return s.tracking_on; }, 90s);
  ASSERT_TRUE(tracking.has_value()) << "the station never switched tracking on";
  // The arm stood at the ready pose when tracking went on.
  const auto at_ready =
      observer.JointStates(robot_id, tracking->time_us - 300'000, tracking->time_us);
  ASSERT_FALSE(at_ready.empty());
  const std::vector<double> ready_goals = JointValues(at_ready.back(), true);
  // Follow the hand away from the ready pose, then kill the station.
  SleepUntilWall(tracking->time_us + 3 * kSecondUs);
  station->Signal(SIGKILL);
  const std::int64_t kill_us = dds::WallClockMicros();
  ASSERT_EQ(station->WaitForExit(10s), 128 + SIGKILL);

  const auto timed_out = observer.WaitForStatus(
      robot_id, [](const auto& s) { return s.operator_link == handpick_LINK_TIMED_OUT; }, 15s);
  ASSERT_TRUE(timed_out.has_value()) << "the robot never reported the link timed out";
  std::cout << "[figure] station SIGKILL → LINK_TIMED_OUT status in "
            << (timed_out->time_us - kill_us) / 1000 << " ms (safe_state_after 1000 ms)"
            << std::endl;
  EXPECT_TRUE(timed_out->rearm_required);
  // It moves back to the ready pose (the configured safe state) and stays there.
  double from_ready = INFINITY;
  const auto at_kill = observer.JointStates(robot_id, kill_us - 200'000, kill_us);
  ASSERT_FALSE(at_kill.empty());
  EXPECT_GT(MaxDifference(JointValues(at_kill.back(), true), ready_goals), 0.05)
      << "the arm was at the ready pose already: the check below would prove nothing";
  for (int poll = 0; poll < 150 && from_ready >= kAtPoseRad; ++poll) {
    std::this_thread::sleep_for(100ms);
    const auto latest = observer.JointStates(robot_id, dds::WallClockMicros() - 200'000);
    if (!latest.empty()) from_ready = MaxDifference(JointValues(latest.back(), true), ready_goals);
  }
  EXPECT_LT(from_ready, kAtPoseRad)
      << "the arm did not go to its configured safe state (ready pose)";
  ASSERT_TRUE(observer.WaitForStatus(
      robot_id, [](const auto& s) { return !s.arm_moving; }, 15s));
  std::this_thread::sleep_for(500ms);  // no status change from here on

  // A newcomer (a restarted station, a monitor) gets the current status from the history.
  const std::int64_t joined_us = dds::WallClockMicros();
  RobotObserver newcomer(domain);
  const auto seen = newcomer.WaitForStatus(
      robot_id, [](const auto&) { return true; }, 10s);
  ASSERT_TRUE(seen.has_value()) << "a newcomer did not get the robot's status";
  const double seen_after_ms = static_cast<double>(dds::WallClockMicros() - joined_us) / 1000;
  std::cout << "[figure] newcomer saw the status " << seen_after_ms
            << " ms after joining (status period 20 s)" << std::endl;
  EXPECT_LT(seen->time_us, joined_us) << "that status was fresh, not the transient-local history";
  EXPECT_LT(seen_after_ms, 5000);
  EXPECT_EQ(seen->operator_link, handpick_LINK_TIMED_OUT);
  EXPECT_TRUE(seen->rearm_required);
  EXPECT_EQ(system_testing::Stop(*robot, 15s), 0);
}

// Joint states of one window: how many, their seq gaps, and the longest interval between them.
struct Cadence {
  std::size_t samples = 0;
  std::uint64_t missing = 0;
  std::int64_t longest_gap_us = 0;
};

Cadence CadenceOf(const std::vector<handpick_JointState>& states) {
  Cadence c;
  c.samples = states.size();
  for (std::size_t i = 1; i < states.size(); ++i) {
    c.missing += states[i].seq - states[i - 1].seq - 1;
    c.longest_gap_us = std::max(c.longest_gap_us, states[i].time_us - states[i - 1].time_us);
  }
  return c;
}

TEST(ProcessFaultTest, AKilledMonitorChangesNothingAtTheRobot) {
  const std::uint32_t domain = TestDomain(2);
  const std::string robot_id = "flt-monitor";
  RobotObserver observer(domain);
  auto robot = system_testing::StartRobot(
      domain, robot_id,
      {"--hardware", "sim", "--config", system_testing::QuickRobotConfigFile().string(),
       "--state-dir", (system_testing::TestDirectory() / "monitor-state").string()});
  auto station = system_testing::StartStation(
      domain, robot_id,
      {"--fruits", "3", "--auto-start", "--duration", "120", "--config",
       system_testing::NoPickStationConfigFile().string()});
  auto echo = system_testing::StartMonitor(domain, {"echo", "joint_state", "--json"});
  auto stats = system_testing::StartMonitor(domain, {"stats", "--seconds", "100"});
  const auto tracking = observer.WaitForStatus(
      robot_id, [](const auto& s) { return s.tracking_on; }, 90s);
  ASSERT_TRUE(tracking.has_value()) << "the station never switched tracking on";
  ASSERT_TRUE(echo->ReadLine(10s).has_value()) << "the echo monitor received nothing";

  const std::int64_t window_us = 3 * kSecondUs;
  const std::int64_t a_from = dds::WallClockMicros() + 500'000;
  SleepUntilWall(a_from + window_us);
  const std::int64_t kill_us = dds::WallClockMicros();
  echo->Signal(SIGKILL);
  stats->Signal(SIGKILL);
  ASSERT_EQ(echo->WaitForExit(10s), 128 + SIGKILL);
  ASSERT_EQ(stats->WaitForExit(10s), 128 + SIGKILL);
  SleepUntilWall(kill_us + window_us + 200'000);

  const Cadence a = CadenceOf(observer.JointStates(robot_id, a_from, a_from + window_us));
  const Cadence b = CadenceOf(observer.JointStates(robot_id, kill_us, kill_us + window_us));
  std::cout << "[figure] joint states 3 s before / after the monitor SIGKILL: " << a.samples
            << " / " << b.samples << ", missing " << a.missing << " / " << b.missing
            << ", longest gap " << a.longest_gap_us / 1000 << " / " << b.longest_gap_us / 1000
            << " ms" << std::endl;
  ASSERT_GT(a.samples, 50u);
  const double ratio = static_cast<double>(b.samples) / static_cast<double>(a.samples);
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.25);
  EXPECT_LE(b.missing, b.samples / 100) << "joint states were lost after the monitor died";
  EXPECT_LT(b.longest_gap_us, 250'000) << "the robot's telemetry stalled after the monitor died";
  for (const handpick_RobotStatus& s : observer.Statuses(robot_id)) {
    if (s.time_us < kill_us) continue;
    EXPECT_EQ(s.mode, handpick_MODE_PICKING_READY) << "status " << s.seq;
    EXPECT_EQ(s.operator_link, handpick_LINK_OK) << "status " << s.seq;
    EXPECT_TRUE(s.tracking_on) << "status " << s.seq;
  }
  for (const handpick_Fault& f : observer.Faults(robot_id, kill_us)) {
    ADD_FAILURE() << "a fault after the monitor died: " << dds::TextOf(f.text);
  }
  system_testing::Stop(*station, 10s);
  EXPECT_EQ(system_testing::Stop(*robot, 15s), 0);
}

}  // namespace
}  // namespace handpick::fault_testing
