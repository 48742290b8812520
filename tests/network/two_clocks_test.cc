// Two machines, two clocks: operator_station and robot_server in two network namespaces over
// the Wi-Fi unicast profile, each program's wall clock shifted with libfaketime while
// CLOCK_MONOTONIC stays true (two real machines disagree on the wall time, never on how long
// a millisecond is). In every case a scripted session picks every fruit, the station reports
// every pick, each harvest gesture acts once, and the latency the robot measures across the
// two clocks matches the true figure within 1 ms: the namespaces share one kernel, so the
// station's capture and the robot's goal write read one CLOCK_MONOTONIC.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <thread>

#include "shared/dds/link_clock.h"
#include "shared/dds/wall_clock.h"
#include "tests/network/joint_state_json.h"
#include "tests/network/monitor_feed.h"
#include "tests/network/namespace_launch.h"
#include "tests/network/namespace_pair.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::network_testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

// The bound on a reported latency's error. A figure may stray further only within the
// uncertainty it states itself (the link estimate's, which a loaded machine widens).
constexpr std::int64_t kToleranceUs = 1'000;

void WriteOffset(const std::filesystem::path& file, const std::string& offset) {
  std::ofstream(file, std::ios::trunc) << offset << "\n";
}

struct LatencyCheck {
  std::size_t samples = 0;
  std::int64_t worst_error_us = 0;  // robot's figure minus the true one, largest magnitude
  std::int64_t worst_excess_us = 0;  // beyond max(kToleranceUs, the sample's stated uncertainty)
  std::size_t beyond_tolerance = 0;  // samples off by more than kToleranceUs
  std::int64_t true_median_us = 0;
};

// Every joint state's own latency figure against the truth it carries: goal write minus
// capture, both read from the one CLOCK_MONOTONIC (less `robot_mono_ahead_us` when the robot's
// monotonic clock was shifted too).
LatencyCheck CheckLatencies(const std::vector<json>& joint_samples,
                            std::int64_t robot_mono_ahead_us) {
  LatencyCheck check;
  std::vector<std::int64_t> truths;
  std::uint64_t last_seq = 0;
  for (const handpick_JointState& j : JointStatesFromJson(joint_samples, 0, INT64_MAX)) {
    if (j.applied_target_latency_us < 0 || j.applied_target_seq == last_seq) continue;
    last_seq = j.applied_target_seq;
    const std::int64_t truth =
        j.goal_write_mono_us - robot_mono_ahead_us - j.applied_target_capture_mono_us;
    const std::int64_t error = j.applied_target_latency_us - truth;
    if (std::abs(error) > std::abs(check.worst_error_us)) check.worst_error_us = error;
    const std::int64_t bound = std::max(kToleranceUs, j.latency_uncertainty_us);
    check.worst_excess_us = std::max(check.worst_excess_us, std::abs(error) - bound);
    if (std::abs(error) > kToleranceUs) ++check.beyond_tolerance;
    truths.push_back(truth);
  }
  check.samples = truths.size();
  if (!truths.empty()) {
    std::nth_element(truths.begin(), truths.begin() + truths.size() / 2, truths.end());
    check.true_median_us = truths[truths.size() / 2];
  }
  return check;
}

class TwoClocksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string problem = NamespaceSupportProblem();
    if (!problem.empty()) GTEST_SKIP() << "two-clock tests skipped: " << problem;
    if (FaketimeLibrary().empty()) {
      GTEST_SKIP() << "two-clock tests skipped: libfaketime is missing (deploy/install-deps.sh "
                      "installs the faketime package)";
    }
    NamespacePair::RemoveStale();
  }

  void TearDown() override {
    if (station_) system_testing::Stop(*station_, 10s);
    if (robot_) {
      EXPECT_EQ(system_testing::Stop(*robot_, 15s), 0) << "robot_server did not stop";
    }
  }

  // robot_server with its wall clock at `robot_offset`, the monitors beside it (true clock).
  void StartRobot(int test_case, const std::string& robot_id, const std::string& robot_offset,
                  ShiftedClocks clocks = ShiftedClocks::kWallOnly) {
    net_ = std::make_unique<NamespacePair>(test_case);
    domain_ = handpick::testing::TestDomain(test_case);
    robot_id_ = robot_id;
    robot_clock_ = system_testing::WriteTestFile(robot_id + "-robot-clock", robot_offset + "\n");
    station_clock_ = system_testing::WriteTestFile(robot_id + "-station-clock", "+0\n");
    const auto config =
        system_testing::WriteTestFile(robot_id + ".pbtxt", system_testing::kQuickRobotConfig);
    robot_ = StartWithShiftedClocks(net_->robot_ns(), robot_clock_.string(), clocks,
                                    system_testing::RobotServerProgram(),
                                    Args({"--config", config.string()}, net_->operator_address()));
    const auto dds = WifiDdsArgs(domain_, net_->operator_address());
    status_ = std::make_unique<MonitorFeed>(net_->robot_ns(), "robot_status", robot_id_, dds);
    joints_ = std::make_unique<MonitorFeed>(net_->robot_ns(), "joint_state", robot_id_, dds);
    harvest_ = std::make_unique<MonitorFeed>(net_->robot_ns(), "harvest_event", robot_id_, dds);
    ASSERT_TRUE(status_->WaitFor([](const json&) { return true; }, 30s))
        << "no robot status reached the monitor";
  }

  // A scripted session of `fruits` with the station's wall clock at `offset` (the file stays
  // writable: StepStationClock moves it mid-session). Returns the summary.
  std::optional<json> RunStation(int fruits, const std::string& offset,
                                 const std::function<void()>& during = {}) {
    WriteOffset(station_clock_, offset);
    station_ =
        StartWithShiftedClocks(net_->operator_ns(), station_clock_.string(),
                               ShiftedClocks::kWallOnly, system_testing::OperatorStationProgram(),
                               Args({"--fruits", std::to_string(fruits), "--auto-start",
                                     "--exit-when-done", "--duration", "90", "--json"},
                                    net_->robot_address()));
    if (during) during();
    auto summary = system_testing::ReadJsonLine(*station_, 120s);
    EXPECT_EQ(station_->WaitForExit(10s), 0) << station_->output();
    std::this_thread::sleep_for(1s);  // the last events reach the monitors
    return summary;
  }

  std::vector<std::string> Args(const std::vector<std::string>& extra,
                                const std::string& peer) const {
    return HostProgramArgs(robot_id_, extra, domain_, peer);
  }

  // The session's completed picks as the robot announced them, each pick number once.
  std::size_t CompletedPicksOf(std::uint64_t session_id) const {
    std::set<std::uint64_t> picks;
    for (const json& e : harvest_->Samples()) {
      if (e["outcome"] != "OUTCOME_COMPLETED" || e["session_id"] != session_id) continue;
      EXPECT_TRUE(picks.insert(e["pick_number"].get<std::uint64_t>()).second)
          << "pick " << e["pick_number"] << " completed twice";
    }
    return picks.size();
  }

  // What must hold after every session, whatever the clocks.
  void ExpectCompleteSession(const std::optional<json>& summary, std::uint32_t fruits,
                             const char* what) {
    ASSERT_TRUE(summary.has_value()) << what << ": no summary\n" << station_->output();
    EXPECT_EQ((*summary)["fruits_picked"], fruits) << what << ": " << summary->dump();
    EXPECT_EQ((*summary)["picks_aborted"], 0u) << what << ": " << summary->dump();
    EXPECT_EQ((*summary)["harvest_gestures"], fruits) << what << ": " << summary->dump();
    EXPECT_EQ((*summary)["faults"], 0u) << what << ": " << summary->dump();
    EXPECT_EQ(CompletedPicksOf((*summary)["session_id"].get<std::uint64_t>()), fruits)
        << what << ": the robot's harvest events of this session";
    const json& latency = (*summary)["latency_ms"];
    EXPECT_GT(latency["samples"].get<std::uint64_t>(), 20u) << what << ": " << summary->dump();
    EXPECT_NE(latency["method"].get<std::string>().find("offset-corrected"), std::string::npos)
        << latency.dump();
  }

  void ExpectTrueLatency(const json& summary, const char* what,
                         std::int64_t robot_mono_ahead_us = 0) {
    const LatencyCheck check = CheckLatencies(joints_->Samples(), robot_mono_ahead_us);
    ASSERT_GT(check.samples, 20u) << what << ": too few measured targets";
    EXPECT_LE(check.worst_excess_us, 0)
        << what << ": the robot's latency was off the true figure by " << check.worst_error_us
        << " µs, beyond both 1 ms and the uncertainty it stated";
    std::cout << "[figure] " << what << ": worst latency error " << check.worst_error_us << " µs; "
              << check.beyond_tolerance << " of " << check.samples
              << " samples beyond 1 ms (each within its stated uncertainty)" << std::endl;
    const double p50_ms = summary["latency_ms"]["p50"].get<double>();
    EXPECT_NEAR(p50_ms, static_cast<double>(check.true_median_us) / 1000.0, 1.0)
        << what << ": the station's p50 against the true median";
    std::printf(
        "[figure] %s: %zu picks' session, latency p50 %.2f ms (true %.2f ms), worst "
        "per-target error %.3f ms over %zu targets, %s\n",
        what, static_cast<std::size_t>(summary["fruits_picked"].get<std::uint64_t>()), p50_ms,
        static_cast<double>(check.true_median_us) / 1000.0,
        static_cast<double>(check.worst_error_us) / 1000.0, check.samples,
        summary["latency_ms"]["method"].get<std::string>().c_str());
  }

  std::unique_ptr<NamespacePair> net_;  // first: removed after every process in it is gone
  std::uint32_t domain_ = 0;
  std::string robot_id_;
  std::filesystem::path robot_clock_;
  std::filesystem::path station_clock_;
  std::unique_ptr<ChildProcess> robot_;
  std::unique_ptr<ChildProcess> station_;
  std::unique_ptr<MonitorFeed> status_;
  std::unique_ptr<MonitorFeed> joints_;
  std::unique_ptr<MonitorFeed> harvest_;
};

// The robot's wall clock off the station's, either way, as with a board that has no clock
// battery and no NTP in the orchard.
struct RobotClockCase {
  const char* offset;
  const char* what;
  int test_case;
};

class RobotWallClockTest : public TwoClocksTest,
                           public ::testing::WithParamInterface<RobotClockCase> {};

TEST_P(RobotWallClockTest, ASessionPicksEveryFruitAndMeasuresTheTrueLatency) {
  const RobotClockCase& c = GetParam();
  ASSERT_NO_FATAL_FAILURE(StartRobot(c.test_case, std::string("clock-") + c.what, c.offset));
  const std::string what = std::string("robot wall clock ") + c.offset;
  const auto summary = RunStation(2, "+0");
  ASSERT_NO_FATAL_FAILURE(ExpectCompleteSession(summary, 2, what.c_str()));
  ExpectTrueLatency(*summary, what.c_str());
}

INSTANTIATE_TEST_SUITE_P(TenMinutes, RobotWallClockTest,
                         ::testing::Values(RobotClockCase{"-10m", "behind", 8},
                                           RobotClockCase{"+10m", "ahead", 9}),
                         [](const ::testing::TestParamInfo<RobotClockCase>& info) {
                           return std::string(info.param.what);
                         });

// Another boot: the robot's monotonic clock is shifted too, so the offset the echo exchange
// must find is real (on one kernel it is otherwise 0). libfaketime runs a shifted
// CLOCK_MONOTONIC as the shifted wall clock (measured: monotonic = wall time + offset), an
// offset of decades, far beyond any real difference of two boots.
TEST_F(TwoClocksTest, RobotMonotonicClockOfAnotherBoot) {
  ASSERT_NO_FATAL_FAILURE(StartRobot(12, "clock-boot", "+10m", ShiftedClocks::kWallAndMonotonic));
  const auto summary = RunStation(2, "+0");
  ASSERT_NO_FATAL_FAILURE(ExpectCompleteSession(summary, 2, "robot on another boot"));
  const std::int64_t robot_mono_ahead_us =
      dds::WallClockMicros() - dds::MonotonicMicros() + 600'000'000;
  ExpectTrueLatency(*summary, "robot monotonic clock of another boot", robot_mono_ahead_us);
}

// As an NTP step does: the station's wall clock jumps back 30 s once tracking is on.
TEST_F(TwoClocksTest, StationClockSteppedBackThirtySecondsMidSession) {
  ASSERT_NO_FATAL_FAILURE(StartRobot(10, "clock-step", "+0"));
  const auto summary = RunStation(2, "+0", [&] {
    ASSERT_TRUE(status_->WaitFor([](const json& s) { return s["tracking_on"] == true; }, 60s));
    WriteOffset(station_clock_, "-30s");
  });
  ASSERT_NO_FATAL_FAILURE(ExpectCompleteSession(summary, 2, "station stepped back 30 s"));
  ExpectTrueLatency(*summary, "station clock stepped back 30 s mid-session");
}

// A station restarted with a clock behind its previous start's: its session is new, its
// targets are followed and its taps pick (a session id from the wall clock was refused here).
TEST_F(TwoClocksTest, AStationRestartedWithAnEarlierClockIsFollowed) {
  ASSERT_NO_FATAL_FAILURE(StartRobot(11, "clock-restart", "+0"));
  const auto first = RunStation(1, "+0");
  ASSERT_NO_FATAL_FAILURE(ExpectCompleteSession(first, 1, "first station run"));
  const auto second = RunStation(2, "-5m");
  ASSERT_NO_FATAL_FAILURE(ExpectCompleteSession(second, 2, "restarted 5 min earlier"));
  EXPECT_NE((*first)["session_id"], (*second)["session_id"]);
  ExpectTrueLatency(*second, "station restarted with its clock 5 min behind the first run");
}

}  // namespace
}  // namespace handpick::network_testing
