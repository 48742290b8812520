#include "operator_station/monitor/stats_collector.h"

#include <gtest/gtest.h>

#include "operator_station/monitor/stats_report.h"
#include "shared/dds/text_field.h"

namespace handpick::monitor {
namespace {

template <class T>
T Sample(const char* robot_id) {
  T s{};
  dds::SetText(s.robot_id, robot_id);
  return s;
}

handpick_JointState Joint(const char* robot, std::int64_t time_us, std::uint64_t target_seq,
                          std::int64_t latency_us) {
  auto s = Sample<handpick_JointState>(robot);
  s.time_us = time_us;
  s.applied_target_seq = target_seq;
  s.goal_write_time_us = time_us;
  s.applied_target_capture_time_us = time_us - latency_us;
  s.applied_target_latency_us = latency_us;
  return s;
}

handpick_HarvestEvent Pick(handpick_HarvestOutcome outcome, std::int64_t duration_us,
                           handpick_HarvestPhase phase = handpick_PHASE_IDLE) {
  auto s = Sample<handpick_HarvestEvent>("arm1");
  s.outcome = outcome;
  s.duration_us = duration_us;
  s.phase = phase;
  return s;
}

TEST(StatsCollector, LatencyAndRatePerRobotFromTheSamplesOwnFields) {
  StatsCollector collector(1000);
  // arm1 at 50 Hz (20 ms), a new target every cycle with latency 10, 20, 30, 10, ...
  for (int i = 0; i < 51; ++i) {
    collector.Add(Joint("arm1", 1'000'000 + i * 20'000, 100 + i, 10'000 * (1 + i % 3)));
  }
  // arm2 at 10 Hz, one target for the whole time.
  for (int i = 0; i < 11; ++i) collector.Add(Joint("arm2", 5'000'000 + i * 100'000, 9, 1'000));
  const StatsReport report = collector.Report(3.0);
  ASSERT_EQ(report.robots.size(), 2u);
  const RobotStatsReport& arm1 = report.robots[0];
  EXPECT_EQ(arm1.robot_id, "arm1");
  EXPECT_EQ(arm1.joint_states, 51u);
  EXPECT_DOUBLE_EQ(arm1.joint_state_rate_hz, 50.0);
  EXPECT_EQ(arm1.latency_ms.count, 50u);  // the first state only primes the tracker
  EXPECT_EQ(arm1.latency_ms.min, 10.0);
  EXPECT_EQ(arm1.latency_ms.p50, 20.0);
  EXPECT_EQ(arm1.latency_ms.max, 30.0);
  const RobotStatsReport& arm2 = report.robots[1];
  EXPECT_DOUBLE_EQ(arm2.joint_state_rate_hz, 10.0);
  EXPECT_EQ(arm2.latency_ms.count, 0u);
  EXPECT_EQ(report.seconds, 3.0);
}

TEST(StatsCollector, TargetRateFromSendTimes) {
  StatsCollector collector(10);
  for (int i = 0; i < 31; ++i) {
    auto target = Sample<handpick_TargetPose>("arm1");
    target.send_time_us = 7'000'000 + i * 33'333;
    collector.Add(target);
  }
  const RobotStatsReport robot = collector.Report(1.0).robots.at(0);
  EXPECT_EQ(robot.targets, 31u);
  EXPECT_NEAR(robot.target_rate_hz, 30.0, 0.01);
  EXPECT_EQ(robot.joint_states, 0u);
  EXPECT_EQ(robot.joint_state_rate_hz, 0.0);
}

TEST(StatsCollector, PicksCountWholePicksOnly) {
  StatsCollector collector(10);
  collector.Add(Pick(handpick_OUTCOME_STARTED, 0));
  collector.Add(Pick(handpick_OUTCOME_COMPLETED, 4'000'000));
  collector.Add(Pick(handpick_OUTCOME_COMPLETED, 200'000, handpick_PHASE_CUT));  // one step
  collector.Add(Pick(handpick_OUTCOME_COMPLETED, 6'000'000));
  collector.Add(Pick(handpick_OUTCOME_ABORTED, 1'000'000));
  collector.Add(Pick(handpick_OUTCOME_TIMEOUT, 9'000'000));
  const RobotStatsReport robot = collector.Report(10.0).robots.at(0);
  EXPECT_EQ(robot.picks_completed, 2u);
  EXPECT_EQ(robot.picks_aborted, 1u);
  EXPECT_EQ(robot.picks_timed_out, 1u);
  EXPECT_EQ(robot.pick_duration_ms.count, 2u);
  EXPECT_EQ(robot.pick_duration_ms.min, 4000.0);
  EXPECT_EQ(robot.pick_duration_ms.max, 6000.0);
}

TEST(StatsCollector, FaultsCountRaisedOnesByCode) {
  StatsCollector collector(10);
  auto fault = Sample<handpick_Fault>("arm1");
  fault.active = true;
  fault.code = handpick_FAULT_BAD_TARGET;
  collector.Add(fault);
  collector.Add(fault);
  fault.code = handpick_FAULT_SERVO_TIMEOUT;
  collector.Add(fault);
  fault.active = false;  // cleared
  collector.Add(fault);
  const RobotStatsReport robot = collector.Report(1.0).robots.at(0);
  EXPECT_EQ(robot.faults_raised, (std::map<std::string, std::uint64_t>{
                                     {"FAULT_BAD_TARGET", 2}, {"FAULT_SERVO_TIMEOUT", 1}}));
}

TEST(StatsCollector, SeriesBeyondCapacityCountAsDropped) {
  StatsCollector collector(3);
  for (int i = 0; i < 10; ++i) collector.Add(Joint("arm1", i * 20'000 + 1, i + 1, 5'000));
  const RobotStatsReport robot = collector.Report(1.0).robots.at(0);
  EXPECT_EQ(robot.latency_ms.count, 3u);
  EXPECT_EQ(robot.latency_dropped, 6u);
}

TEST(StatsReport, JsonHasTheDocumentedShape) {
  StatsCollector collector(10);
  collector.Add(Joint("arm1", 1'000'000, 1, 5'000));
  collector.Add(Joint("arm1", 1'020'000, 2, 7'000));
  collector.Add(Pick(handpick_OUTCOME_COMPLETED, 3'000'000));
  const nlohmann::json j = ToJson(collector.Report(2.0));
  EXPECT_EQ(j["seconds"], 2.0);
  const nlohmann::json& arm1 = j["robots"]["arm1"];
  EXPECT_EQ(arm1["latency_ms"]["count"], 1u);
  EXPECT_EQ(arm1["latency_ms"]["p99"], 7.0);
  for (const char* key : {"mean", "p50", "p90", "p99", "max", "min"}) {
    EXPECT_TRUE(arm1["latency_ms"].contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(arm1["joint_state_rate_hz"].get<double>(), 50.0);
  EXPECT_EQ(arm1["joint_states"], 2u);
  EXPECT_EQ(arm1["targets"], 0u);
  EXPECT_EQ(arm1["picks"]["completed"], 1u);
  EXPECT_EQ(arm1["picks"]["duration_ms"]["max"], 3000.0);
  EXPECT_TRUE(arm1["faults"].is_object());
  const std::string text = FormatStatsText(collector.Report(2.0));
  EXPECT_NE(text.find("robot arm1"), std::string::npos) << text;
  EXPECT_NE(text.find("1 completed"), std::string::npos) << text;
}

TEST(StatsReport, EmptyReportSaysNothingWasReceived) {
  StatsCollector collector(10);
  const StatsReport report = collector.Report(1.0);
  EXPECT_TRUE(ToJson(report)["robots"].empty());
  EXPECT_NE(FormatStatsText(report).find("nothing received"), std::string::npos);
}

}  // namespace
}  // namespace handpick::monitor
