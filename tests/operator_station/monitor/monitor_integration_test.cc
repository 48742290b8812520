// handpick-monitor against real processes over real DDS on loopback: monitor_test_publisher
// publishes known samples with the real writers; the monitor's output must show them.
// Timing asserts are safety bounds only (generous for a loaded 2-core machine).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "shared/dds/reader.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/watched_writer.h"
#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/operator_station/monitor/monitor_test_values.h"
#include "tests/support/built_program.h"
#include "tests/support/child_process.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/process_run.h"

namespace handpick::monitor::testing {

using handpick::testing::ProcessResult;
using handpick::testing::RunProcess;
namespace {

using namespace std::chrono_literals;
using handpick::testing::ChildProcess;
using nlohmann::json;

constexpr auto kRunTimeout = 60s;

std::string MonitorProgram() { return handpick::testing::BuiltProgram(HANDPICK_MONITOR_PROGRAM); }

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class MonitorIntegrationTest : public ::testing::Test {
 protected:
  void UseDomain(int test_case) { domain_ = handpick::testing::TestDomain(test_case); }

  void StartPublisher() {
    std::vector<std::string> args = {"--robot-id", kRobotId};
    const auto dds_args = handpick::testing::LoopbackArgs(domain_);
    args.insert(args.end(), dds_args.begin(), dds_args.end());
    publisher_ = std::make_unique<ChildProcess>(
        handpick::testing::BuiltProgram(HANDPICK_MONITOR_TEST_PUBLISHER), args);
    ASSERT_TRUE(publisher_->WaitForLine("ready", 30s)) << "publisher did not start";
  }

  void TearDown() override {
    if (!publisher_) return;
    publisher_->CloseStdin();
    EXPECT_EQ(publisher_->WaitForExit(30s), 0);
  }

  std::vector<std::string> MonitorArgs(std::vector<std::string> args, std::uint32_t domain) {
    const auto dds_args = handpick::testing::LoopbackArgs(domain);
    args.insert(args.end(), dds_args.begin(), dds_args.end());
    return args;
  }

  ProcessResult Monitor(std::vector<std::string> args) {
    return RunProcess(MonitorProgram(), MonitorArgs(std::move(args), domain_), kRunTimeout);
  }

  std::uint32_t domain_ = 0;
  std::unique_ptr<ChildProcess> publisher_;
};

TEST_F(MonitorIntegrationTest, StatusOnceShowsThePublishedRobot) {
  UseDomain(0);
  StartPublisher();
  const ProcessResult run = Monitor({"status", "--once", "--timeout", "30"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 2u) << run.out;  // header + one robot
  EXPECT_EQ(lines[0].rfind("ROBOT", 0), 0u) << run.out;
  for (const char* part : {"arm7", "picking_ready", "grip", " on ", " ok ", " 7 ", "4.2s", "50%",
                           "bad_target", " 31/33/35/37 ", " -20/-10/0/10 "}) {
    EXPECT_NE(lines[1].find(part), std::string::npos) << "'" << part << "' in: " << lines[1];
  }
}

// The health check of the hardware guide, for scripts: one JSON object per robot.
TEST_F(MonitorIntegrationTest, StatusOnceJsonCarriesTheServoTemperaturesAndLoads) {
  UseDomain(5);
  StartPublisher();
  const ProcessResult run = Monitor({"status", "--once", "--json", "--timeout", "30"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u) << run.out;  // one robot, no header
  const json robot = json::parse(lines[0]);
  EXPECT_EQ(robot["robot_id"], kRobotId);
  EXPECT_EQ(robot["mode"], "MODE_PICKING_READY");
  EXPECT_EQ(robot["fruit_count"], kFruitCount);
  EXPECT_GE(robot["age_s"].get<double>(), 0.0);
  ASSERT_EQ(robot["joints"].size(), 4u) << lines[0];
  const char* names[] = {"waist", "shoulder", "elbow", "wrist_pitch"};
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(robot["joints"][j]["name"], names[j]);
    EXPECT_DOUBLE_EQ(robot["joints"][j]["temperature_c"].get<double>(), JointTemperatureC(j));
    EXPECT_DOUBLE_EQ(robot["joints"][j]["load_fraction"].get<double>(), JointLoadFraction(j));
  }
}

TEST_F(MonitorIntegrationTest, LateJoinerEchoGetsTheTransientLocalStatus) {
  UseDomain(1);
  StartPublisher();
  std::this_thread::sleep_for(1500ms);  // the status was written once, long before we join
  const ProcessResult run =
      Monitor({"echo", "robot_status", "--json", "--count", "1", "--robot-id", kRobotId});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u) << run.out;
  const json status = json::parse(lines[0]);
  EXPECT_EQ(status["robot_id"], kRobotId);
  EXPECT_EQ(status["wire_version"], dds::kWireVersion);
  EXPECT_EQ(status["seq"], 1u);
  EXPECT_EQ(status["mode"], "MODE_PICKING_READY");
  EXPECT_EQ(status["harvest_phase"], "PHASE_GRIP");
  EXPECT_EQ(status["last_fault"], "FAULT_BAD_TARGET");
  EXPECT_EQ(status["operator_link"], "LINK_OK");
  EXPECT_EQ(status["harvest_gesture"], "GESTURE_PINCH");
  EXPECT_EQ(status["fruit_count"], kFruitCount);
  EXPECT_EQ(status["targets_rejected"], 3u);
  EXPECT_EQ(status["last_pick_duration_us"], kLastPickDurationUs);
  EXPECT_EQ(status["speed_fraction"], 0.5);
  EXPECT_EQ(status["tracking_on"], true);
  EXPECT_EQ(status["estop_latched"], false);
  ASSERT_EQ(status["self_check"].size(), 2u);
  EXPECT_EQ(status["self_check"][1]["result"], "CHECK_FAILED");
  EXPECT_EQ(status["self_check"][1]["detail"], "no reply");
}

TEST_F(MonitorIntegrationTest, EchoJointStatePrintsEveryFieldAsJson) {
  UseDomain(2);
  StartPublisher();
  const ProcessResult run = Monitor({"echo", "handpick_joint_state", "--json", "--count", "3"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 3u) << run.out;
  std::uint64_t previous_seq = 0;
  for (const std::string& line : lines) {
    const json state = json::parse(line);
    EXPECT_EQ(state["robot_id"], kRobotId);
    EXPECT_GT(state["seq"].get<std::uint64_t>(), previous_seq);
    previous_seq = state["seq"];
    ASSERT_EQ(state["joints"].size(), 4u);
    ASSERT_EQ(state["tools"].size(), 2u);
    for (int i = 0; i < 4; ++i) {
      EXPECT_DOUBLE_EQ(state["joints"][i]["position_rad"].get<double>(), JointPosition(i));
    }
    EXPECT_EQ(state["tools"][1]["goal_rad"], kGripperGoalRad);
    EXPECT_EQ(state["cutter_on"], true);
    const auto target_seq = state["applied_target_seq"].get<std::uint64_t>();
    EXPECT_EQ(target_seq, TargetSeqOfCycle(state["seq"].get<std::uint64_t>() - 1));
    const auto latency_us = state["applied_target_latency_us"].get<std::int64_t>();
    const bool first_write = state["seq"].get<std::uint64_t>() % 2 == 1;
    if (first_write) {
      EXPECT_EQ(latency_us, LatencyUsOfTarget(target_seq)) << line;
    } else {  // the repeat write of the same target, one cycle later
      EXPECT_GE(latency_us, LatencyUsOfTarget(target_seq)) << line;
    }
  }
}

TEST_F(MonitorIntegrationTest, StatsComputesLatencyPicksAndFaultsFromTheFields) {
  UseDomain(3);
  StartPublisher();
  const ProcessResult run = Monitor({"stats", "--seconds", "2", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u) << run.out;
  const json report = json::parse(lines[0]);
  EXPECT_GT(report["seconds"].get<double>(), 1.0);
  ASSERT_TRUE(report["robots"].contains(kRobotId)) << lines[0];
  const json& robot = report["robots"][kRobotId];
  // Only 10, 20 or 30 ms exist at first writes; the 20 ms later repeats must not be counted.
  const json& latency = robot["latency_ms"];
  EXPECT_GT(latency["count"].get<int>(), 3) << lines[0];
  const std::set<double> published = {10.0, 20.0, 30.0};
  for (const char* key : {"p50", "p90", "p99", "max", "min"}) {
    EXPECT_TRUE(published.count(latency[key].get<double>())) << key << ": " << lines[0];
  }
  EXPECT_GT(robot["joint_state_rate_hz"].get<double>(), 5.0);
  EXPECT_LT(robot["joint_state_rate_hz"].get<double>(), 100.0);
  EXPECT_GT(robot["target_rate_hz"].get<double>(), 2.0);
  EXPECT_LT(robot["target_rate_hz"].get<double>(), 50.0);
  EXPECT_GT(robot["picks"]["completed"].get<int>(), 0) << lines[0];
  EXPECT_EQ(robot["picks"]["duration_ms"]["max"], kPickDurationUs / 1000.0);
  EXPECT_EQ(robot["picks"]["duration_ms"]["min"], kPickDurationUs / 1000.0);
  EXPECT_GT(robot["faults"]["FAULT_BAD_TARGET"].get<int>(), 0) << lines[0];
  // The fault written before the window is history, not something that happened in it.
  EXPECT_FALSE(report["robots"].contains(kHistoryRobotId)) << lines[0];
  EXPECT_FALSE(robot["faults"].contains("FAULT_SERVO_OVERLOAD")) << lines[0];
}

TEST_F(MonitorIntegrationTest, EchoOfAnEventTopicStartsWithTheHistory) {
  UseDomain(7);
  StartPublisher();
  const ProcessResult run =
      Monitor({"echo", "fault", "--json", "--count", "1", "--robot-id", kHistoryRobotId});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json fault = json::parse(run.out);
  EXPECT_EQ(fault["robot_id"], kHistoryRobotId);
  EXPECT_EQ(fault["code"], "FAULT_SERVO_OVERLOAD");
  EXPECT_EQ(fault["severity"], "SEVERITY_ERROR");
  EXPECT_EQ(fault["active"], true);
}

TEST_F(MonitorIntegrationTest, AMonitorOnAnotherDomainSeesNothing) {
  UseDomain(4);
  StartPublisher();
  const std::uint32_t other = handpick::testing::TestDomain(5);
  const ProcessResult run = RunProcess(
      MonitorProgram(), MonitorArgs({"status", "--once", "--timeout", "2"}, other), kRunTimeout);
  EXPECT_EQ(run.exit_code, 1) << run.out;
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find("no robot on domain " + std::to_string(other) +
                         "; is robot_server running with the same --domain?"),
            std::string::npos)
      << run.err;
}

template <class T>
bool NoWriterEverMatched(const dds::Reader<T>& reader) {
  const auto matched = reader.Matched();
  return matched.ok() && matched->total_count == 0 && matched->current_count == 0;
}

TEST_F(MonitorIntegrationTest, MonitorsNeverWriteOperatorTopicsAndStopOnSigint) {
  UseDomain(6);
  const dds::Participant participant =
      dds::MakeParticipant(handpick::testing::LoopbackFlags(domain_));
  dds::Reader<handpick_TargetPose> targets(participant);
  dds::Reader<handpick_GestureEvent> gestures(participant);
  dds::Reader<handpick_OperatorCommand> commands(participant);
  dds::Writer<handpick_RobotStatus> status_writer(participant);
  dds::WatchedWriter<handpick_JointState> joint_writer(participant);
  ChildProcess status_monitor(MonitorProgram(), MonitorArgs({"status"}, domain_));
  ChildProcess stats_monitor(MonitorProgram(),
                             MonitorArgs({"stats", "--seconds", "120", "--json"}, domain_));
  ASSERT_TRUE(status_writer.WaitForMatched(1, 30s).ok()) << "status monitor never matched";
  ASSERT_TRUE(joint_writer.watchers().WaitForMatched(1, 30s).ok()) << "stats monitor never matched";
  auto status = dds::MakeSample<handpick_RobotStatus>("arm9");
  status.time_us = dds::WallClockMicros();
  ASSERT_TRUE(status_writer.Write(status).ok());
  for (int i = 0; i < 20; ++i) {
    auto state = dds::MakeSample<handpick_JointState>("arm9");
    state.time_us = dds::WallClockMicros();
    ASSERT_TRUE(joint_writer.Write(state).ok());
    std::this_thread::sleep_for(20ms);
  }
  const auto header = status_monitor.ReadLine(30s);
  ASSERT_TRUE(header.has_value()) << status_monitor.output();
  EXPECT_EQ(header->rfind("ROBOT", 0), 0u) << *header;
  const auto line = status_monitor.ReadLine(30s);
  ASSERT_TRUE(line.has_value()) << status_monitor.output();
  EXPECT_EQ(line->rfind("arm9", 0), 0u) << status_monitor.output();
  std::this_thread::sleep_for(1s);  // time for any writer of theirs to be discovered
  EXPECT_TRUE(NoWriterEverMatched(targets));
  EXPECT_TRUE(NoWriterEverMatched(gestures));
  EXPECT_TRUE(NoWriterEverMatched(commands));
  status_monitor.Signal(SIGINT);
  stats_monitor.Signal(SIGINT);
  EXPECT_EQ(status_monitor.WaitForExit(30s), 0);
  EXPECT_EQ(stats_monitor.WaitForExit(30s), 0) << stats_monitor.output();
  const auto report = stats_monitor.ReadLine(5s);
  ASSERT_TRUE(report.has_value());
  EXPECT_GT(json::parse(*report)["robots"]["arm9"]["joint_states"].get<int>(), 0) << *report;
}

// The monitor's harvest log takes a pick's joint goals from the joint state in effect when the
// pick started, even when that joint state arrives after the start event: the watchers' copy
// of joint states comes from a relay thread, the events directly, in no common order.
TEST_F(MonitorIntegrationTest, TheHarvestLogWaitsForTheJointStateOfAPicksStart) {
  UseDomain(8);
  const dds::Participant participant =
      dds::MakeParticipant(handpick::testing::LoopbackFlags(domain_));
  dds::WatchedWriter<handpick_JointState> joints(participant);
  dds::Writer<handpick_HarvestEvent> events(participant);
  const auto db = std::filesystem::temp_directory_path() /
                  ("handpick-late-joints-" + std::to_string(getpid()) + ".sqlite");
  std::filesystem::remove(db);
  ChildProcess keeper(MonitorProgram(),
                      MonitorArgs({"log", "--db", db.string(), "--robot-id", "arm-late"}, domain_));
  ASSERT_TRUE(joints.watchers().WaitForMatched(1, 30s).ok()) << keeper.output();
  ASSERT_TRUE(events.WaitForMatched(1, 30s).ok()) << keeper.output();
  const auto joint_state = [&](std::int64_t time_us, double goal) {
    auto s = dds::MakeSample<handpick_JointState>("arm-late");
    s.time_us = time_us;
    for (auto& joint : s.joints) joint.goal_rad = goal;
    ASSERT_TRUE(joints.Write(s).ok());
  };
  const auto event = [&](std::int64_t time_us, handpick_HarvestOutcome outcome) {
    auto e = dds::MakeSample<handpick_HarvestEvent>("arm-late");
    e.session_id = 77;
    e.pick_number = 1;
    e.phase = outcome == handpick_OUTCOME_STARTED ? handpick_PHASE_GRIP : handpick_PHASE_IDLE;
    e.outcome = outcome;
    e.duration_us = outcome == handpick_OUTCOME_STARTED ? 0 : 100'000;
    e.time_us = time_us;
    ASSERT_TRUE(events.Write(e).ok());
  };
  const std::int64_t start_us = dds::WallClockMicros();
  joint_state(start_us - 50'000, 0.1);  // before the arm reached the fruit
  event(start_us, handpick_OUTCOME_STARTED);
  std::this_thread::sleep_for(500ms);   // the monitor has polled the start meanwhile
  joint_state(start_us - 5'000, 0.4);   // late: the goals in effect at the start
  joint_state(start_us + 10'000, 0.7);  // the pick moving the arm on
  event(start_us + 100'000, handpick_OUTCOME_COMPLETED);
  joint_state(start_us + 110'000, 0.7);
  std::this_thread::sleep_for(1s);
  keeper.Signal(SIGINT);
  ASSERT_EQ(keeper.WaitForExit(30s), 0) << keeper.output();
  const auto goals =
      RunProcess("/usr/bin/sqlite3",
                 {"-readonly", db.string(), "SELECT joint_goals_rad FROM picks"}, kRunTimeout);
  ASSERT_EQ(goals.exit_code, 0) << goals.err;
  const json read = json::parse(goals.out);
  ASSERT_EQ(read.size(), 4u) << goals.out;
  for (const auto& goal : read) EXPECT_DOUBLE_EQ(goal.get<double>(), 0.4) << goals.out;
  std::filesystem::remove(db);
}

}  // namespace
}  // namespace handpick::monitor::testing
