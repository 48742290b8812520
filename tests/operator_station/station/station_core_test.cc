// StationCore alone, with time and the robot's samples passed in: the auto-start and its
// resends, the command script, done detection, the summary's counts, and the busy hook.
#include "operator_station/station/station_core.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "operator_station/sources/scripted_operator.h"
#include "operator_station/station/operator_commands.h"
#include "operator_station/station/self_check_line.h"
#include "shared/dds/text_field.h"

namespace handpick::station {
namespace {

constexpr std::uint64_t kSession = 4242;
constexpr std::int64_t kStartUs = 1'000'000'000;  // any steady-clock reading
constexpr std::int64_t kSecondUs = 1'000'000;

// The commands the core writes, in order (a resend appears again with the same seq).
class RecordingSink final : public CommandSink {
 public:
  void Write(handpick_OperatorCommand& command) override { written.push_back(command); }
  std::vector<handpick_OperatorCommand> written;
};

StationCoreOptions Options() {
  StationCoreOptions options;
  options.robot_id = "arm1";
  options.station_id = "bench";
  options.session_id = kSession;
  return options;
}

class StationCoreTest : public ::testing::Test {
 protected:
  void Make(StationCoreOptions options) {
    core_ = std::make_unique<StationCore>(std::move(options), sink_);
    core_->Start(now_);
  }

  SessionPhase TickAt(std::int64_t now_us, bool source_ended = false) {
    now_ = now_us;
    return core_->Tick(
        {.now_us = now_, .source_ended = source_ended, .command_reader_matched = reader_matched_});
  }

  // The robot's status echoing command `seq` of session `session`.
  void Status(handpick_RobotMode mode, std::uint64_t seq, bool tracking = false,
              bool arm_moving = false, std::uint64_t session = kSession) {
    handpick_RobotStatus status{};
    status.mode = mode;
    status.last_command_seq = seq;
    status.last_command_session_id = session;
    status.tracking_on = tracking;
    status.arm_moving = arm_moving;
    core_->OnStatus(status);
  }

  void RobotAppears() {
    Status(handpick_MODE_IDLE, 0, false, false, 0);
    core_->OnJointState(handpick_JointState{}, now_);
    reader_matched_ = true;
  }

  // Auto-start through to tracking, each step echoed at once.
  void AutoStartToTracking() {
    RobotAppears();
    TickAt(now_);
    Status(handpick_MODE_PICKING_READY, sink_.written.back().seq);
    TickAt(now_ + 100'000);
    Status(handpick_MODE_PICKING_READY, sink_.written.back().seq, true);
    TickAt(now_ + 100'000);
  }

  std::vector<handpick_CommandKind> Kinds() const {
    std::vector<handpick_CommandKind> kinds;
    for (const auto& command : sink_.written) kinds.push_back(command.kind);
    return kinds;
  }

  RecordingSink sink_;
  std::unique_ptr<StationCore> core_;
  std::int64_t now_ = kStartUs;
  bool reader_matched_ = false;
};

StationCoreOptions AutoStart() {
  StationCoreOptions options = Options();
  options.auto_start = true;
  return options;
}

TEST_F(StationCoreTest, AutoStartSendsReadyThenTrackingAsEachIsEchoed) {
  Make(AutoStart());
  EXPECT_EQ(TickAt(now_ + 500'000), SessionPhase::kWaitingForRobot);
  EXPECT_TRUE(sink_.written.empty());  // nobody to hear it yet
  RobotAppears();
  EXPECT_EQ(TickAt(now_ + 20'000), SessionPhase::kWaitingForReady);
  ASSERT_EQ(Kinds(), std::vector{handpick_CMD_PICKING_READY_MODE});
  const handpick_OperatorCommand ready = sink_.written[0];  // a copy: the sink grows
  EXPECT_EQ(ready.session_id, kSession);
  EXPECT_STREQ(ready.station_id, "bench");
  EXPECT_STREQ(ready.robot_id, "arm1");

  Status(handpick_MODE_PICKING_READY, ready.seq, false, /*arm_moving=*/true);
  EXPECT_EQ(TickAt(now_ + 20'000), SessionPhase::kWaitingForReady);  // not settled yet
  Status(handpick_MODE_PICKING_READY, ready.seq);
  EXPECT_EQ(TickAt(now_ + 20'000), SessionPhase::kWaitingForTracking);
  ASSERT_EQ(Kinds(), (std::vector{handpick_CMD_PICKING_READY_MODE, handpick_CMD_TRACKING_ON}));
  EXPECT_GT(sink_.written[1].seq, ready.seq);

  Status(handpick_MODE_PICKING_READY, sink_.written[1].seq, /*tracking=*/true);
  EXPECT_EQ(TickAt(now_ + 20'000), SessionPhase::kRunning);
  EXPECT_EQ(sink_.written.size(), 2u);
}

TEST_F(StationCoreTest, WaitsForTheCommandReaderBeforeTheFirstCommand) {
  Make(AutoStart());
  RobotAppears();
  reader_matched_ = false;
  EXPECT_EQ(TickAt(now_ + 5 * kSecondUs), SessionPhase::kWaitingForRobot);
  EXPECT_TRUE(sink_.written.empty());
}

TEST_F(StationCoreTest, StartupCommandIsResentEveryTwoSecondsUntilEchoed) {
  Make(AutoStart());
  RobotAppears();
  TickAt(now_);
  ASSERT_EQ(sink_.written.size(), 1u);
  const std::int64_t sent = now_;
  const std::uint64_t seq = sink_.written[0].seq;
  TickAt(sent + kStartCommandResendUs - 1);
  EXPECT_EQ(sink_.written.size(), 1u);
  TickAt(sent + kStartCommandResendUs);
  ASSERT_EQ(sink_.written.size(), 2u);
  EXPECT_EQ(sink_.written[1].seq, seq);  // the same command, which the robot applies once
  EXPECT_EQ(sink_.written[1].kind, handpick_CMD_PICKING_READY_MODE);
  TickAt(sent + 2 * kStartCommandResendUs - 1);
  EXPECT_EQ(sink_.written.size(), 2u);
  TickAt(sent + 2 * kStartCommandResendUs);
  EXPECT_EQ(sink_.written.size(), 3u);

  // An echo of another session's seq says nothing about this one's.
  Status(handpick_MODE_IDLE, seq, false, false, kSession + 1);
  TickAt(sent + 3 * kStartCommandResendUs);
  EXPECT_EQ(sink_.written.size(), 4u);

  // Echoed while the arm still moves: no more resends, still waiting for it to settle.
  Status(handpick_MODE_PICKING_READY, seq, false, /*arm_moving=*/true);
  EXPECT_EQ(TickAt(sent + 5 * kStartCommandResendUs), SessionPhase::kWaitingForReady);
  EXPECT_EQ(sink_.written.size(), 4u);
}

TEST_F(StationCoreTest, GivesUpWhenTheRobotNeverAppears) {
  Make(AutoStart());
  EXPECT_EQ(TickAt(kStartUs + 30 * kSecondUs - 1), SessionPhase::kWaitingForRobot);
  EXPECT_EQ(TickAt(kStartUs + 30 * kSecondUs), SessionPhase::kGaveUp);
  EXPECT_EQ(core_->StartupWaitTimeoutS(), 30);
  EXPECT_NE(std::string(core_->StartupWaitWhat()).find("the robot"), std::string::npos);
  EXPECT_TRUE(sink_.written.empty());
}

TEST_F(StationCoreTest, TheDurationAlsoBoundsTheWaitForTheRobot) {
  StationCoreOptions options = AutoStart();
  options.duration_s = 3;
  Make(std::move(options));
  EXPECT_EQ(TickAt(kStartUs + 3 * kSecondUs - 1), SessionPhase::kWaitingForRobot);
  EXPECT_EQ(TickAt(kStartUs + 3 * kSecondUs), SessionPhase::kGaveUp);
  EXPECT_TRUE(core_->StartupCutByDuration());
  EXPECT_EQ(core_->StartupWaitTimeoutS(), 3);
  EXPECT_EQ(core_->WorkNotDone(), "robot 'arm1' was never seen");
}

TEST_F(StationCoreTest, ADurationLongerThanTheStepLeavesItsOwnLimit) {
  StationCoreOptions options = AutoStart();
  options.duration_s = 600;
  Make(std::move(options));
  EXPECT_EQ(TickAt(kStartUs + 30 * kSecondUs), SessionPhase::kGaveUp);
  EXPECT_FALSE(core_->StartupCutByDuration());
  EXPECT_EQ(core_->StartupWaitTimeoutS(), 30);
}

TEST_F(StationCoreTest, ScriptTimesCountFromTrackingOn) {
  StationCoreOptions options = AutoStart();
  options.script = ParseCommandScript("1:speed=0.5,1:gesture=1,3:e-stop");
  Make(std::move(options));
  now_ += 10 * kSecondUs;  // the start-up took a while
  AutoStartToTracking();
  ASSERT_EQ(core_->phase(), SessionPhase::kRunning);
  const std::int64_t tracking_on = now_;
  sink_.written.clear();
  TickAt(tracking_on + kSecondUs - 1);
  EXPECT_TRUE(sink_.written.empty());
  TickAt(tracking_on + kSecondUs);
  ASSERT_EQ(Kinds(), (std::vector{handpick_CMD_SET_SPEED, handpick_CMD_SET_HARVEST_GESTURE}));
  EXPECT_DOUBLE_EQ(sink_.written[0].speed_fraction, 0.5);
  EXPECT_EQ(sink_.written[1].harvest_gesture, handpick_GESTURE_PINCH);
  TickAt(tracking_on + 3 * kSecondUs);
  ASSERT_EQ(sink_.written.size(), 3u);
  EXPECT_EQ(sink_.written[2].kind, handpick_CMD_EMERGENCY_STOP);
  TickAt(tracking_on + 60 * kSecondUs);
  EXPECT_EQ(sink_.written.size(), 3u);  // each item once
}

TEST_F(StationCoreTest, DoneOnceTheScriptedPicksAreFinishedAndTheRobotIsIdle) {
  StationCoreOptions options = Options();
  options.exit_when_done = true;
  Make(std::move(options));
  Status(handpick_MODE_PICKING_READY, 0);
  EXPECT_EQ(TickAt(now_ + 60 * kSecondUs), SessionPhase::kRunning);  // the source goes on
  // The source ended during the last pick: not done while the robot picks.
  Status(handpick_MODE_HARVESTING, 0);
  EXPECT_EQ(TickAt(now_ + kSecondUs, true), SessionPhase::kRunning);
  EXPECT_EQ(TickAt(now_ + 5 * kSecondUs, true), SessionPhase::kRunning);
  Status(handpick_MODE_PICKING_READY, 0);
  const std::int64_t idle = now_ + 100'000;
  EXPECT_EQ(TickAt(idle, true), SessionPhase::kRunning);
  EXPECT_EQ(TickAt(idle + kDoneQuietUs - 1, true), SessionPhase::kRunning);
  EXPECT_EQ(TickAt(idle + kDoneQuietUs, true), SessionPhase::kDone);
}

TEST_F(StationCoreTest, NeverDoneWithoutExitWhenDoneButTheDurationEndsIt) {
  StationCoreOptions options = Options();
  options.duration_s = 5;
  Make(std::move(options));
  EXPECT_EQ(TickAt(kStartUs + 4 * kSecondUs, true), SessionPhase::kRunning);
  EXPECT_EQ(TickAt(kStartUs + 5 * kSecondUs - 1, true), SessionPhase::kRunning);
  EXPECT_EQ(TickAt(kStartUs + 5 * kSecondUs, true), SessionPhase::kDone);
}

TEST_F(StationCoreTest, RobotIsBusyWhilePicking) {
  Make(Options());
  Status(handpick_MODE_HARVESTING, 0);
  TickAt(now_ + 20'000);
  EXPECT_TRUE(core_->robot_busy());
  Status(handpick_MODE_PICKING_READY, 0);
  TickAt(now_ + 20'000);
  EXPECT_FALSE(core_->robot_busy());
}

handpick_HarvestEvent Harvest(handpick_HarvestOutcome outcome, std::int64_t duration_us,
                              std::uint64_t session = kSession) {
  handpick_HarvestEvent event{};
  event.session_id = session;
  event.outcome = outcome;
  event.duration_us = duration_us;
  return event;
}

handpick_Fault Fault(handpick_FaultSeverity severity, std::uint64_t session = kSession) {
  handpick_Fault fault{};
  fault.session_id = session;
  fault.severity = severity;
  return fault;
}

handpick_JointState Applied(std::uint64_t target_seq, std::int64_t latency_us) {
  handpick_JointState state{};
  state.applied_target_seq = target_seq;
  state.applied_target_latency_us = latency_us;
  state.latency_uncertainty_us = 200;
  return state;
}

// --exit-when-done exits 1 unless the robot was seen and a fruit was picked.
TEST_F(StationCoreTest, TheWorkIsDoneOnlyWithTheRobotSeenAndAFruitPicked) {
  Make(Options());
  EXPECT_EQ(core_->WorkNotDone(), "robot 'arm1' was never seen");
  RobotAppears();
  EXPECT_EQ(core_->WorkNotDone(), "no fruit was picked");
  core_->OnHarvestEvent(Harvest(handpick_OUTCOME_ABORTED, kSecondUs));
  EXPECT_EQ(core_->WorkNotDone(), "no fruit was picked");
  core_->OnHarvestEvent(Harvest(handpick_OUTCOME_COMPLETED, kSecondUs));
  EXPECT_EQ(core_->WorkNotDone(), "");
}

TEST_F(StationCoreTest, SummaryCountsThisSessionsPicksFaultsAndLatencies) {
  StationCoreOptions options = Options();
  options.fruits_to_pick = 3;
  Make(std::move(options));
  EXPECT_TRUE(core_->OnHarvestEvent(Harvest(handpick_OUTCOME_STARTED, 0)));
  EXPECT_TRUE(core_->OnHarvestEvent(Harvest(handpick_OUTCOME_COMPLETED, 2 * kSecondUs)));
  EXPECT_TRUE(core_->OnHarvestEvent(Harvest(handpick_OUTCOME_COMPLETED, 4 * kSecondUs)));
  EXPECT_TRUE(core_->OnHarvestEvent(Harvest(handpick_OUTCOME_ABORTED, kSecondUs)));
  EXPECT_FALSE(core_->OnHarvestEvent(Harvest(handpick_OUTCOME_COMPLETED, kSecondUs, 7)));
  EXPECT_TRUE(core_->OnFault(Fault(handpick_SEVERITY_ERROR)));
  EXPECT_TRUE(core_->OnFault(Fault(handpick_SEVERITY_WARNING)));
  EXPECT_FALSE(core_->OnFault(Fault(handpick_SEVERITY_CRITICAL, 7)));
  core_->OnJointState(Applied(1, 10'000), now_);
  core_->OnJointState(Applied(1, 10'000), now_);  // the same target again: one sample
  core_->OnJointState(Applied(2, 30'000), now_);
  core_->OnJointState(Applied(3, -1), now_);     // not measured
  core_->OnJointState(Applied(0, 5'000), now_);  // no target applied yet

  const SessionSummary s = core_->Summarize(
      {.frames = 100, .hand_frames = 80, .harvest_gestures = 4}, kStartUs + 12 * kSecondUs);
  EXPECT_EQ(s.fruits_total, 3u);
  EXPECT_EQ(s.fruits_picked, 2u);
  EXPECT_EQ(s.picks_aborted, 1u);
  EXPECT_DOUBLE_EQ(s.mean_pick_s, 3.0);
  EXPECT_DOUBLE_EQ(s.time_per_fruit_s, 6.0);
  EXPECT_DOUBLE_EQ(s.duration_s, 12.0);
  EXPECT_EQ(s.faults, 1u);
  EXPECT_EQ(s.latency_ms.count, 2u);
  EXPECT_DOUBLE_EQ(s.latency_ms.max, 30.0);
  EXPECT_EQ(s.latency_method, "one-way, offset-corrected ±0.20 ms");
  EXPECT_EQ(s.frames, 100u);
  EXPECT_EQ(s.hand_frames, 80u);
  EXPECT_EQ(s.harvest_gestures, 4u);
  EXPECT_EQ(s.session_id, kSession);
  EXPECT_FALSE(s.robot_seen);
}

TEST_F(StationCoreTest, SummaryCountsGesturesAsFruitsWithoutAPlan) {
  Make(Options());
  Status(handpick_MODE_IDLE, 0);
  const SessionSummary s = core_->Summarize({.harvest_gestures = 5}, kStartUs);
  EXPECT_EQ(s.fruits_total, 5u);
  EXPECT_TRUE(s.robot_seen);
  EXPECT_EQ(s.latency_method, "not measured: no clock exchange with the robot yet");
  EXPECT_EQ(s.link_round_trip_ms, -1);
}

TEST_F(StationCoreTest, CommandsAndGesturesShareOneSequence) {
  Make(Options());
  const std::uint64_t first = core_->SendCommand(handpick_CMD_ZERO_MODE, 0);
  const std::uint64_t gesture = core_->NextSeq();
  const std::uint64_t second = core_->SendCommand(handpick_CMD_PICK, 0);
  EXPECT_EQ(gesture, first + 1);
  EXPECT_EQ(second, gesture + 1);
}

// The hook the station calls instead of casting: it reaches the scripted operator through the
// interface, and there it holds the script still.
// README: `t` tracking on (or off again), `T` tracking off; the key help says the same.
TEST(OperatorKeysTest, TTogglesTrackingAndCapitalTOnlyTurnsItOff) {
  EXPECT_EQ(CommandByKey('t', false), handpick_CMD_TRACKING_ON);
  EXPECT_EQ(CommandByKey('t', true), handpick_CMD_TRACKING_OFF);
  EXPECT_EQ(CommandByKey('T', false), handpick_CMD_TRACKING_OFF);
  EXPECT_EQ(CommandByKey('T', true), handpick_CMD_TRACKING_OFF);
  const std::string help = KeyHelp();
  EXPECT_NE(help.find("  t tracking on/off  T tracking off  "), std::string::npos) << help;
  EXPECT_NE(help.find("  space/e e-stop  "), std::string::npos) << help;
}

TEST(HandSourceHooks, SetRobotBusyHoldsTheScriptedOperatorStill) {
  sources::ScriptedOperatorOptions options;
  options.realtime = false;
  options.fruit_count = 4;
  sources::ScriptedOperator scripted(options);
  sources::HandSourceInterface& source = scripted;
  EXPECT_EQ(source.FruitsToPick(), 4u);
  hand::HandFrame frame;
  for (int i = 0; i < 10; ++i) source.Next(&frame, std::chrono::milliseconds(100));
  source.SetRobotBusy(true);
  EXPECT_TRUE(scripted.waiting());
  source.Next(&frame, std::chrono::milliseconds(100));
  const std::int64_t held = scripted.truth().script_time_us;
  source.Next(&frame, std::chrono::milliseconds(100));
  EXPECT_EQ(scripted.truth().script_time_us, held);
  source.SetRobotBusy(false);
  source.Next(&frame, std::chrono::milliseconds(100));
  source.Next(&frame, std::chrono::milliseconds(100));
  EXPECT_GT(scripted.truth().script_time_us, held);
}

TEST(SelfCheckLineTest, NamesEachJointsResultOnlyOnceTheActiveCheckRan) {
  handpick_RobotStatus status{};
  const char* names[] = {"communication", "joint_motion", "waist",
                         "shoulder",      "elbow",        "wrist_pitch"};
  for (std::size_t i = 0; i < std::size(names); ++i)
    dds::SetText(status.self_check[i].name, names[i]);
  status.self_check_count = std::size(names);
  status.self_check[0].result = handpick_CHECK_PASSED;  // a passive item alone: not shown
  EXPECT_EQ(SelfCheckLine(status), "");
  status.self_check[2].result = handpick_CHECK_PASSED;
  status.self_check[3].result = handpick_CHECK_FAILED;
  status.self_check[4].result = handpick_CHECK_RUNNING;
  EXPECT_EQ(SelfCheckLine(status), "check waist ok, shoulder FAILED, elbow running, wrist_pitch -");
}

TEST(SelfCheckLineTest, UnknownOrHostileItemsAndCountsAreNotShown) {
  handpick_RobotStatus status{};
  dds::SetText(status.self_check[0].name, "EVIL\x1b]0;owned\x07");
  status.self_check[0].result = handpick_CHECK_FAILED;
  dds::SetText(status.self_check[1].name, "elbow");
  status.self_check[1].result = static_cast<handpick_SelfCheckResult>(77);
  status.self_check_count = 4'000'000'000u;
  EXPECT_EQ(SelfCheckLine(status), "check elbow ?");
}

}  // namespace
}  // namespace handpick::station
