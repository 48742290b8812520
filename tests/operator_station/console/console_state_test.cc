// The console's state model: what a snapshot says after given samples (pure, no DDS).
#include "operator_station/console/console_state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "operator_station/console/hand_reading.h"
#include "shared/dds/text_field.h"

namespace handpick::console {
namespace {

constexpr std::int64_t kT0 = 1'700'000'000'000'000;  // a wall-clock time, microseconds

// A right hand palm down over the box centre with every finger stretched away from the user.
handpick_HandFrameSample OpenRightHand() {
  handpick_HandFrameSample s{};
  s.hand_present = true;
  s.palm_position_mm = {0, 200, 0};
  s.palm_normal = {0, -1, 0};
  s.fingertips_mm[0] = {-80, 200, -30};  // thumb to the left of a right hand
  for (int f = 1; f < 5; ++f) s.fingertips_mm[f] = {-40.0 + 25 * f, 200, -90};
  return s;
}

handpick_JointState Joints(std::int64_t time_us, double position_rad) {
  handpick_JointState s{};
  s.time_us = time_us;
  for (auto& j : s.joints) {
    j.position_rad = position_rad;
    j.temperature_c = 30;
    j.load_fraction = 0.2;
  }
  return s;
}

TEST(HandReadingTest, OpenRightHandHasFiveFingersOnTheRight) {
  const handpick_HandFrameSample hand = OpenRightHand();
  EXPECT_EQ(CountExtendedFingers(hand), 5);
  EXPECT_EQ(EstimateHandSide(hand), "right");
}

TEST(HandReadingTest, MirroredHandIsLeftAndFistHasNoFingers) {
  handpick_HandFrameSample hand = OpenRightHand();
  hand.fingertips_mm[0].x = 80;
  EXPECT_EQ(EstimateHandSide(hand), "left");
  for (auto& tip : hand.fingertips_mm) tip = {10, 190, -20};  // curled into the palm
  EXPECT_EQ(CountExtendedFingers(hand), 0);
}

TEST(HandReadingTest, NoHandOrNanIsUnknown) {
  handpick_HandFrameSample hand = OpenRightHand();
  hand.palm_normal = {NAN, 0, 0};
  EXPECT_EQ(EstimateHandSide(hand), "unknown");
  hand.hand_present = false;
  EXPECT_EQ(EstimateHandSide(hand), "unknown");
  EXPECT_EQ(CountExtendedFingers(hand), 0);
}

TEST(ConsoleStateTest, EmptyStateSaysNothingSeen) {
  const ConsoleState state;
  const auto snapshot = state.Snapshot(kT0, 0);
  EXPECT_EQ(snapshot["type"], "state");
  EXPECT_FALSE(snapshot["robot"]["seen"]);
  EXPECT_FALSE(snapshot["hand"]["present"]);
  EXPECT_TRUE(snapshot["joints"]["arm"].empty());
  EXPECT_TRUE(snapshot["plot"].empty());
}

TEST(ConsoleStateTest, HandAndTargetAppearWithTheirAge) {
  ConsoleState state;
  state.OnHandFrame(OpenRightHand(), kT0);
  handpick_TargetPose target{};
  target.hand_present = true;
  target.position_m = {0.1, 0.3, 0.05};
  state.OnTarget(target, kT0);
  const auto hand = state.Snapshot(kT0 + 40'000, 0)["hand"];
  EXPECT_TRUE(hand["present"]);
  EXPECT_EQ(hand["side"], "right");
  EXPECT_EQ(hand["fingers_extended"], 5);
  EXPECT_DOUBLE_EQ(hand["age_ms"], 40.0);
  EXPECT_EQ(hand["palm_mm"][1], 200.0);
  EXPECT_EQ(hand["fingertips_mm"].size(), 5u);
  EXPECT_DOUBLE_EQ(hand["target"]["position_m"][1], 0.3);
}

TEST(ConsoleStateTest, PlotsKeepOneMinuteAtTenPointsASecond) {
  ConsoleState state;
  for (int i = 0; i < 70 * 50; ++i) state.OnJointState(Joints(kT0 + i * 20'000, i * 1e-4), kT0);
  const auto history = state.PlotHistory();
  ASSERT_GE(history.size(), 599u);
  EXPECT_LE(history.size(), 601u);
  const double span_ms = history.back()["t"].get<double>() - history.front()["t"].get<double>();
  EXPECT_LE(span_ms, 60'000.0);
  EXPECT_GE(span_ms, 59'800.0);
  // A snapshot carries only the points newer than asked for.
  const std::int64_t since = state.newest_plot_us() - 500'000;
  const auto plot = state.Snapshot(kT0, since)["plot"];
  EXPECT_EQ(plot.size(), 5u);
  EXPECT_GT(plot.front()["t"].get<double>(), static_cast<double>(since) / 1000.0);
}

TEST(ConsoleStateTest, LatencyCountsEachAppliedTargetOnce) {
  ConsoleState state;
  handpick_JointState joints = Joints(kT0, 0);
  joints.applied_target_seq = 7;
  joints.applied_target_latency_us = 3'000;  // the robot's figure, across the two clocks
  joints.latency_uncertainty_us = 150;
  state.OnJointState(joints, kT0);
  joints.time_us += 5'000;
  joints.applied_target_latency_us += 5'000;  // same target again: not a new sample
  state.OnJointState(joints, kT0);
  const auto latency = state.Snapshot(kT0, 0)["latency_ms"];
  EXPECT_EQ(latency["count"], 1u);
  EXPECT_DOUBLE_EQ(latency["last"], 3.0);
  EXPECT_DOUBLE_EQ(latency["uncertainty"], 0.15);
}

TEST(ConsoleStateTest, CommandsShowWhenTheRobotAppliedThem) {
  ConsoleState state;
  handpick_OperatorCommand command{};
  command.seq = 4;
  command.kind = handpick_CMD_EMERGENCY_STOP;
  dds::SetText(command.station_id, "laptop");
  state.OnCommand(command);
  handpick_RobotStatus status{};
  status.mode = handpick_MODE_PICKING_READY;
  status.last_command_seq = 3;
  state.OnRobotStatus(status, kT0);
  EXPECT_FALSE(state.Snapshot(kT0, 0)["commands"][0]["applied"]);
  status.mode = handpick_MODE_EMERGENCY_STOP;
  status.estop_latched = true;
  status.last_command_seq = 4;
  state.OnRobotStatus(status, kT0);
  const auto snapshot = state.Snapshot(kT0, 0);
  EXPECT_TRUE(snapshot["commands"][0]["applied"]);
  EXPECT_EQ(snapshot["commands"][0]["command"], "EMERGENCY_STOP");
  EXPECT_EQ(snapshot["robot"]["mode"], "EMERGENCY_STOP");
  EXPECT_TRUE(snapshot["robot"]["estop_latched"]);
  EXPECT_EQ(snapshot["events"].back()["text"], "mode EMERGENCY_STOP");
}

TEST(ConsoleStateTest, FaultsAreActiveUntilCleared) {
  ConsoleState state;
  handpick_Fault fault{};
  fault.code = handpick_FAULT_SERVO_OVER_TEMPERATURE;
  fault.severity = handpick_SEVERITY_ERROR;
  fault.joint_index = 1;
  fault.active = true;
  dds::SetText(fault.text, "shoulder at 72 C");
  state.OnFault(fault);
  auto faults = state.Snapshot(kT0, 0)["faults"];
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0]["code"], "SERVO_OVER_TEMPERATURE");
  EXPECT_EQ(faults[0]["joint"], 1);
  fault.active = false;
  state.OnFault(fault);
  EXPECT_TRUE(state.Snapshot(kT0, 0)["faults"].empty());
}

TEST(ConsoleStateTest, TimePerFruitRunsFromTrackingOnToTheLastPick) {
  ConsoleState state;
  handpick_RobotStatus status{};
  status.tracking_on = true;
  status.time_us = kT0;
  state.OnRobotStatus(status, kT0);
  for (std::uint32_t pick = 1; pick <= 2; ++pick) {
    handpick_HarvestEvent done{};
    done.pick_number = pick;
    done.phase = handpick_PHASE_IDLE;
    done.outcome = handpick_OUTCOME_COMPLETED;
    done.duration_us = 4'000'000;
    done.time_us = kT0 + pick * 7'000'000;
    state.OnHarvestEvent(done);
  }
  const auto harvest = state.Snapshot(kT0, 0)["harvest"];
  EXPECT_DOUBLE_EQ(harvest["time_per_fruit_s"], 7.0);
  EXPECT_DOUBLE_EQ(harvest["mean_pick_s"], 4.0);
  EXPECT_EQ(harvest["picks_seen"], 2u);
}

// The session tiles: figures as the harvest report computes them, from start and end events.
TEST(ConsoleStateTest, TheSessionTilesCountPicksSuccessAndSplitTheTimePerFruit) {
  ConsoleState state;
  EXPECT_TRUE(state.Snapshot(kT0, 0)["harvest"]["session"]["operator_mean_s"].is_null());
  const auto event = [&](std::uint32_t pick, handpick_HarvestOutcome outcome, double at_s) {
    handpick_HarvestEvent e{};
    e.session_id = 0xabc;
    e.pick_number = pick;
    e.phase = handpick_PHASE_IDLE;
    e.outcome = outcome;
    e.time_us = kT0 + static_cast<std::int64_t>(at_s * 1e6);
    state.OnHarvestEvent(e);
  };
  // Pick 1: 10 s automatic. Pick 2 starts 4 s later, aborted. Pick 3 starts 6 s after that: 8 s.
  event(1, handpick_OUTCOME_STARTED, 0);
  event(1, handpick_OUTCOME_COMPLETED, 10);
  event(2, handpick_OUTCOME_STARTED, 14);
  event(2, handpick_OUTCOME_ABORTED, 15);
  event(3, handpick_OUTCOME_STARTED, 21);
  event(3, handpick_OUTCOME_COMPLETED, 29);
  const auto session = state.Snapshot(kT0, 0)["harvest"]["session"];
  EXPECT_EQ(session["session_id"], 0xabc);
  EXPECT_EQ(session["picked"], 2);
  EXPECT_EQ(session["failed"], 1);
  EXPECT_DOUBLE_EQ(session["success_rate"].get<double>(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(session["automatic_mean_s"].get<double>(), 9.0);
  EXPECT_DOUBLE_EQ(session["operator_mean_s"].get<double>(), 6.0)
      << "pick 1's targeting is unknown; pick 3's runs from the end of the aborted pick 2";
}

TEST(ConsoleStateTest, LogsKeepTheNewestEntries) {
  ConsoleState state;
  for (std::uint64_t i = 1; i <= 40; ++i) {
    handpick_OperatorCommand command{};
    command.seq = i;
    state.OnCommand(command);
  }
  const auto commands = state.Snapshot(kT0, 0)["commands"];
  ASSERT_EQ(commands.size(), ConsoleState::kLogEntries);
  EXPECT_EQ(commands.back()["seq"], 40u);
}

TEST(ConsoleStateTest, ARobotSampleThatCannotBeBelievedIsShownAsAFaultForHalfAMinute) {
  ConsoleState state;
  handpick_JointState believable = Joints(kT0, 0.3);
  believable.wire_version = handpick_WIRE_VERSION;
  ASSERT_TRUE(state.Believe(believable, kT0));
  handpick_JointState impossible = believable;
  impossible.joints[2].position_rad = NAN;
  EXPECT_FALSE(state.Believe(impossible, kT0 + 1'000));
  const auto faults = state.Snapshot(kT0 + 2'000, 0)["faults"];
  ASSERT_EQ(faults.size(), 1u) << faults.dump();
  EXPECT_EQ(faults[0]["code"], "INVALID_ROBOT_DATA");
  EXPECT_NE(faults[0]["text"].get<std::string>().find(
                "1 sample(s) from the robot dropped: JointState joints[2].position_rad is NaN"),
            std::string::npos)
      << faults[0]["text"];
  EXPECT_TRUE(state.Snapshot(kT0 + 31'000'000, 0)["faults"].empty())
      << "the fault stays after the robot sends believable samples again";
}

}  // namespace
}  // namespace handpick::console
