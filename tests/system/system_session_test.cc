// Whole sessions over real DDS on loopback: robot_server (simulated arm or the real serial
// driver on handpick-virtual-bus) driven by operator_station, watched by handpick-monitor and
// an in-process observer. Timing bounds are generous safety limits for a loaded 2-core CI.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/process_run.h"
#include "tests/system/motion_checks.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using nlohmann::json;

constexpr auto kRobotUp = 30s;
// The quick settings, and reply timeouts for an emulator that shares two loaded CI cores with
// builds and other tests (the default 3 ms margin is for real servos that answer in
// microseconds). A starved emulator can stall for tens of milliseconds and then answer a request
// after the next one was sent; this test is about a whole session over the serial path, so it
// tolerates such stalls (the fault reactions have their own tests).
const std::string kSerialRobotConfig =
    std::string(kQuickRobotConfig) +
    "servo_bus { reply_timeout_margin_us: 100000 max_consecutive_failures: 25 }\n";
constexpr auto kSessionLimit = 180s;

std::string QuickConfig() { return QuickRobotConfigFile().string(); }

// Runs a scripted session to its end and returns the station's JSON summary.
json RunSession(std::uint32_t domain, const std::string& robot_id, int fruits,
                std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {
      "--fruits", std::to_string(fruits), "--auto-start", "--exit-when-done",
      "--json",   "--duration",           "170"};
  args.insert(args.end(), extra.begin(), extra.end());
  auto station = StartStation(domain, robot_id, args);
  const std::optional<json> summary = ReadJsonLine(*station, kSessionLimit);
  EXPECT_EQ(station->WaitForExit(30s), 0) << "operator_station did not end cleanly";
  return summary.value_or(json::object());
}

void ExpectEveryFruitPicked(const json& summary, int fruits) {
  ASSERT_TRUE(summary.contains("fruits_picked")) << "no session summary: " << summary.dump();
  EXPECT_EQ(summary["fruits_total"], fruits) << summary.dump();
  EXPECT_EQ(summary["fruits_picked"], fruits) << summary.dump();
  EXPECT_EQ(summary["picks_aborted"], 0) << summary.dump();
  EXPECT_EQ(summary["faults"], 0) << summary.dump();
  EXPECT_EQ(summary["robot_seen"], true) << summary.dump();
  EXPECT_GT(summary["latency_ms"]["samples"].get<int>(), 0) << summary.dump();
  EXPECT_GT(summary["latency_ms"]["p50"].get<double>(), 0.0) << summary.dump();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Runs handpick-monitor to its end; its stdout.
std::string RunMonitor(std::uint32_t domain, std::vector<std::string> args, int* exit_code) {
  auto monitor = StartMonitor(domain, std::move(args));
  while (monitor->ReadLine(60s)) {
  }
  *exit_code = monitor->WaitForExit(10s).value_or(-1);
  return monitor->output();
}

// One SQL query on a harvest log with the sqlite3 shell: read independently of handpick's code.
std::string Sql(const std::filesystem::path& db, const std::string& query) {
  const auto result =
      handpick::testing::RunProcess("/usr/bin/sqlite3", {"-readonly", db.string(), query}, 30s);
  EXPECT_EQ(result.exit_code, 0) << "sqlite3 (deploy/install-deps.sh installs it): " << result.err;
  std::string out = result.out;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(SystemSessionTest, AScriptedSessionPicksEveryFruitAndBothHarvestLogsKeepThePicks) {
  const std::uint32_t domain = TestDomain(0);
  const std::filesystem::path state = TestDirectory() / "sys-pick-state";
  const std::filesystem::path monitor_log = TestDirectory() / "monitor-harvest-log.sqlite";
  RobotObserver observer(domain);
  auto robot =
      StartRobot(domain, "sys-pick",
                 {"--hardware", "sim", "--config", QuickConfig(), "--state-dir", state.string()});
  auto keeper =
      StartMonitor(domain, {"log", "--db", monitor_log.string(), "--robot-id", "sys-pick"});
  ASSERT_TRUE(observer.WaitForStatus(
      "sys-pick", [](const auto&) { return true; }, kRobotUp))
      << "robot_server never published a status";
  const std::string station_config =
      WriteTestFile("sys-pick-operator.pbtxt", "operator_name: \"Ana Pereira\"\n").string();
  const json summary =
      RunSession(domain, "sys-pick", 3, {"--config", station_config, "--station-id", "bench-1"});
  ExpectEveryFruitPicked(summary, 3);
  // The robot counts the same picks as the station.
  const auto status = observer.WaitForStatus(
      "sys-pick", [](const handpick_RobotStatus& s) { return s.fruit_count == 3; }, 10s);
  EXPECT_TRUE(status.has_value()) << "the robot's own fruit count never reached 3";
  EXPECT_EQ(Stop(*robot, 15s), 0) << "robot_server did not stop cleanly on SIGTERM";
  EXPECT_EQ(Stop(*keeper, 15s), 0)
      << "handpick-monitor log did not stop cleanly: " << keeper->output();

  // The robot's log in its state folder and the monitor's, kept from the DDS events: three
  // completed picks each, with the grip and cut phases timed, in the session the station ran.
  const std::string session = std::to_string(summary["session_id"].get<std::uint64_t>());
  // Where each pick was, from the joint goals at its start: the same in both logs.
  const std::string targets_sql =
      "SELECT group_concat(printf('%.4f %.4f %.4f', target_x_m, target_y_m, target_z_m), '; ') "
      "FROM (SELECT * FROM picks WHERE target_x_m IS NOT NULL AND session_id = " +
      session + " ORDER BY pick_number)";
  const std::string robot_targets = Sql(state / "harvest-log-sys-pick.sqlite", targets_sql);
  EXPECT_EQ(std::count(robot_targets.begin(), robot_targets.end(), ';'), 2) << robot_targets;
  EXPECT_EQ(Sql(monitor_log, targets_sql), robot_targets);
  for (const auto& db : {state / "harvest-log-sys-pick.sqlite", monitor_log}) {
    SCOPED_TRACE(db.string());
    EXPECT_EQ(Sql(db, "PRAGMA integrity_check"), "ok");
    EXPECT_EQ(Sql(db,
                  "SELECT group_concat(DISTINCT station_id || '/' || operator_name) FROM "
                  "picks WHERE session_id = " +
                      session),
              "bench-1/Ana Pereira")
        << "each pick names the station and operator of its session";
    EXPECT_EQ(Sql(db,
                  "SELECT count(*) FROM picks WHERE outcome = 'OUTCOME_COMPLETED' AND "
                  "session_id = " +
                      session + " AND grip_ms > 0 AND cut_ms > 0"),
              "3");
    EXPECT_EQ(Sql(db, "SELECT picks || ' ' || aborted FROM sessions WHERE session_id = " + session),
              "3 0");
  }
  // And the monitor reads it back for the terminal.
  int code = -1;
  const std::string picks =
      RunMonitor(domain, {"log", "--db", monitor_log.string(), "picks", "--json"}, &code);
  ASSERT_EQ(code, 0) << picks;
  const auto rows = Lines(picks);
  ASSERT_EQ(rows.size(), 3u) << picks;
  EXPECT_EQ(json::parse(rows[0])["outcome"], "OUTCOME_COMPLETED") << picks;
}

TEST(SystemSessionTest, ASessionOnTheRealSerialDriverPicksItsFruits) {
  const std::uint32_t domain = TestDomain(1);
  const std::filesystem::path link = TestDirectory() / "dxl-link";
  auto bus = StartVirtualBus(link);
  RobotObserver observer(domain);
  auto robot = StartRobot(domain, "sys-serial",
                          {"--hardware", "dynamixel:" + link.string(), "--config",
                           WriteTestFile("robot-serial.pbtxt", kSerialRobotConfig).string()});
  ASSERT_TRUE(observer.WaitForStatus(
      "sys-serial", [](const auto&) { return true; }, kRobotUp))
      << "robot_server on the virtual bus never published a status";
  const json summary = RunSession(domain, "sys-serial", 2);
  ExpectEveryFruitPicked(summary, 2);
  // The joint states came from the emulated servos over the serial protocol, fresh each time.
  const auto states = observer.JointStates("sys-serial", 0);
  ASSERT_FALSE(states.empty());
  for (const handpick_ServoState& joint : states.back().joints) EXPECT_FALSE(joint.stale);
  EXPECT_EQ(Stop(*robot, 15s), 0);
  EXPECT_EQ(Stop(*bus, 10s), 0);
}

TEST(SystemSessionTest, AMonitorStartedLateSeesTheCurrentMode) {
  const std::uint32_t domain = TestDomain(2);
  auto robot = StartRobot(domain, "sys-late", {"--config", QuickConfig()});
  auto station = StartStation(domain, "sys-late",
                              {"--commands", "0.5:ready", "--duration", "3", "--config",
                               NoPickStationConfigFile().string()});
  ASSERT_EQ(station->WaitForExit(60s), 0) << "operator_station did not end after --duration";
  // Nobody publishes anything new about the mode now: only the transient-local status tells.
  int code = -1;
  const std::string table =
      RunMonitor(domain, {"status", "--once", "--timeout", "30", "--robot-id", "sys-late"}, &code);
  ASSERT_EQ(code, 0) << table;
  const auto rows = Lines(table);
  ASSERT_EQ(rows.size(), 2u) << table;  // header + this robot
  EXPECT_NE(rows[1].find("sys-late"), std::string::npos) << table;
  EXPECT_NE(rows[1].find("picking_ready"), std::string::npos) << table;

  const std::string echoed = RunMonitor(
      domain, {"echo", "robot_status", "--json", "--count", "1", "--robot-id", "sys-late"}, &code);
  ASSERT_EQ(code, 0) << echoed;
  const json status = json::parse(echoed);
  EXPECT_EQ(status["robot_id"], "sys-late");
  EXPECT_EQ(status["mode"], "MODE_PICKING_READY") << echoed;
  EXPECT_EQ(Stop(*robot, 15s), 0);
}

TEST(SystemSessionTest, TwoRobotsOnOneDomainAreAddressedSeparately) {
  const std::uint32_t domain = TestDomain(3);
  RobotObserver observer(domain);
  auto robot_a = StartRobot(domain, "sys-a", {"--config", QuickConfig()});
  auto robot_b = StartRobot(domain, "sys-b", {"--config", QuickConfig()});
  for (const char* id : {"sys-a", "sys-b"}) {
    ASSERT_TRUE(observer.WaitForStatus(
        id, [](const handpick_RobotStatus& s) { return s.mode == handpick_MODE_IDLE; }, kRobotUp))
        << id << " never reported idle";
  }
  const std::int64_t before_us = dds::WallClockMicros();
  auto station = StartStation(domain, "sys-a",
                              {"--commands", "0.5:zero", "--duration", "3", "--config",
                               NoPickStationConfigFile().string()});
  ASSERT_EQ(station->WaitForExit(60s), 0);
  EXPECT_TRUE(observer.WaitForStatus(
      "sys-a", [](const handpick_RobotStatus& s) { return s.mode == handpick_MODE_ZERO; }, 10s))
      << "robot a did not take its station's zero command";
  // Let b publish a few periodic statuses after the command, then read them all.
  ASSERT_TRUE(observer.WaitForJointStates("sys-b", dds::WallClockMicros(), 10, 10s));
  const auto b_statuses = observer.Statuses("sys-b");
  ASSERT_FALSE(b_statuses.empty());
  for (const handpick_RobotStatus& s : b_statuses) {
    EXPECT_EQ(s.mode, handpick_MODE_IDLE) << "robot b changed mode (seq " << s.seq << ")";
    EXPECT_EQ(s.last_command_seq, 0u) << "robot b applied a command meant for a";
  }
  EXPECT_LT(MaxDrift(observer.JointStates("sys-b", before_us)), 0.005) << "robot b moved";
  EXPECT_GT(MaxDrift(observer.JointStates("sys-a", before_us)), 0.1) << "robot a did not move";
  EXPECT_EQ(Stop(*robot_a, 15s), 0);
  EXPECT_EQ(Stop(*robot_b, 15s), 0);
}

}  // namespace
}  // namespace handpick::system_testing
