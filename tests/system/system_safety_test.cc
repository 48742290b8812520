// The robot's safety behaviour across real processes over real DDS on loopback: a killed
// station (hold, report, no jump on restart, smooth re-arm), the e-stop latch, and the intake
// of malformed targets. Timing bounds are generous safety limits for a loaded 2-core CI.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "tests/support/dds_test_env.h"
#include "tests/system/motion_checks.h"
#include "tests/support/robot_observer.h"
#include "tests/support/system_launch.h"
#include "tests/system/target_injector.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using nlohmann::json;

constexpr auto kRobotUp = 30s;
constexpr std::int64_t kSecondUs = 1'000'000;
// "Stopped": the simulated servos report this little speed once the brake ramp is over.
constexpr double kStillRadS = 0.02;
// "Did not move": well below any motion a target or mode change would cause.
constexpr double kStillRad = 0.005;
// Slack for one control cycle of timing jitter between two joint-state samples.
constexpr double kStepMarginRad = 0.02;

std::string NoPickStationConfig() { return NoPickStationConfigFile().string(); }

bool Stopped(const handpick_RobotStatus& s) {
  return s.mode == handpick_MODE_EMERGENCY_STOP && s.estop_latched;
}

void SleepUntilWall(std::int64_t wall_us) {
  const std::int64_t left = wall_us - dds::WallClockMicros();
  if (left > 0) std::this_thread::sleep_for(std::chrono::microseconds(left));
}

// The first fault line of a running `handpick-monitor echo fault --json` with `code`, raised
// at or after `since_us`.
std::optional<json> NextFaultLine(ChildProcess& monitor, const std::string& code,
                                  std::int64_t since_us, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    const std::optional<json> fault = ReadJsonLine(monitor, left);
    if (!fault) return std::nullopt;
    if ((*fault)["code"] == code && (*fault)["time_us"].get<std::int64_t>() >= since_us) {
      return fault;
    }
  }
  return std::nullopt;
}

class SystemSafetyTest : public ::testing::Test {
 protected:
  void StartRobotOn(int test_case, const std::string& robot_id,
                    const std::filesystem::path& config = QuickRobotConfigFile()) {
    domain_ = TestDomain(test_case);
    robot_id_ = robot_id;
    observer_ = std::make_unique<RobotObserver>(domain_);
    robot_ = StartRobot(domain_, robot_id_, {"--config", config.string()});
    ASSERT_TRUE(Status([](const auto&) { return true; }, kRobotUp))
        << "robot_server never published a status";
  }

  void TearDown() override {
    if (robot_) {
      EXPECT_EQ(Stop(*robot_, 15s), 0) << "robot_server did not stop cleanly";
    }
  }

  std::optional<handpick_RobotStatus> Status(const RobotObserver::StatusTest& test,
                                             std::chrono::milliseconds timeout) {
    return observer_->WaitForStatus(robot_id_, test, timeout);
  }

  // Joint states of [from_us, to_us), after waiting until to_us has passed.
  std::vector<handpick_JointState> JointsBetween(std::int64_t from_us, std::int64_t to_us) {
    SleepUntilWall(to_us + 100'000);
    return observer_->JointStates(robot_id_, from_us, to_us);
  }

  std::uint32_t domain_ = 0;
  std::string robot_id_;
  std::unique_ptr<RobotObserver> observer_;
  std::unique_ptr<ChildProcess> robot_;
};

TEST_F(SystemSafetyTest, AKilledStationMakesTheRobotHoldAndARestartDoesNotJump) {
  ASSERT_NO_FATAL_FAILURE(StartRobotOn(0, "sys-kill"));
  auto faults = StartMonitor(domain_, {"echo", "fault", "--json", "--robot-id", robot_id_});
  auto first = StartStation(
      domain_, robot_id_,
      {"--fruits", "3", "--auto-start", "--duration", "120", "--config", NoPickStationConfig()});
  ASSERT_TRUE(Status([](const handpick_RobotStatus& s) { return s.tracking_on; }, 90s))
      << "the station never switched tracking on";
  // Let the arm follow the hand for a moment, then kill the station mid-tracking.
  ASSERT_TRUE(observer_->WaitForJointStates(robot_id_, dds::WallClockMicros(), 25, 10s));
  const std::int64_t kill_us = dds::WallClockMicros();
  first->Signal(SIGKILL);
  ASSERT_EQ(first->WaitForExit(10s), 128 + SIGKILL);

  // The robot reports the loss: a fault while holding, before the 2 s safe state.
  const std::optional<json> lost = NextFaultLine(*faults, "FAULT_OPERATOR_LINK_LOST", kill_us, 15s);
  ASSERT_TRUE(lost.has_value()) << "no FAULT_OPERATOR_LINK_LOST after the kill";
  EXPECT_LT((*lost)["time_us"].get<std::int64_t>() - kill_us, 2 * kSecondUs) << lost->dump();
  EXPECT_NE((*lost)["text"].get<std::string>().find("holding"), std::string::npos) << lost->dump();
  EXPECT_TRUE(Status(
      [](const handpick_RobotStatus& s) {
        return s.operator_link == handpick_LINK_LOST || s.operator_link == handpick_LINK_TIMED_OUT;
      },
      10s))
      << "the status never showed the link lost";

  // The arm stops: joint velocities ~0 and no drift once the brake ramp is over.
  const auto held = JointsBetween(kill_us + kSecondUs, kill_us + 2 * kSecondUs);
  ASSERT_GE(held.size(), 10u);
  EXPECT_LT(MaxAbsVelocity(held), kStillRadS);
  EXPECT_LT(MaxDrift(held), kStillRad);

  // A new station streams targets but does not re-arm for 5 s: the arm stays where it held.
  auto second = StartStation(domain_, robot_id_,
                             {"--fruits", "3", "--commands", "5:re-arm", "--duration", "14",
                              "--config", NoPickStationConfig()});
  const auto link_back = Status(
      [](const handpick_RobotStatus& s) { return s.operator_link == handpick_LINK_OK; }, 20s);
  ASSERT_TRUE(link_back.has_value())
      << "the restarted station's targets never brought the link back (are they refused?)";
  EXPECT_TRUE(link_back->rearm_required) << "the link came back already re-armed";
  // A new station session numbers its targets from 1 again; that is not a replay.
  EXPECT_EQ(link_back->targets_rejected, 0u)
      << "the robot refused the restarted station's targets (see robot_server's log: 'sequence "
         "number older than the last accepted'); it took them back only once their numbers "
         "passed the killed session's";
  const auto rearmed = Status(
      [](const handpick_RobotStatus& s) {
        return !s.rearm_required && s.operator_link == handpick_LINK_OK;
      },
      20s);
  ASSERT_TRUE(rearmed.has_value()) << "re-arm was not applied";
  auto before_rearm =
      observer_->JointStates(robot_id_, held.front().time_us, rearmed->time_us - 200'000);
  EXPECT_GT(before_rearm.back().time_us - link_back->time_us, kSecondUs)
      << "too short a window with targets flowing before the re-arm";
  EXPECT_LT(MaxDrift(before_rearm), kStillRad) << "the arm moved before it was re-armed";

  // After the re-arm it follows the hand again, never faster than its speed limits.
  const auto following =
      JointsBetween(rearmed->time_us - 200'000, rearmed->time_us + 3 * kSecondUs);
  EXPECT_GT(MaxDrift(following), 0.05) << "the arm did not follow the hand after the re-arm";
  const StepCheck steps =
      CheckSteps(following, ConfiguredJointSpeeds(QuickRobotConfigFile()), kStepMarginRad);
  EXPECT_LE(steps.excess_rad, 0.0) << "joint " << steps.worst_joint << " stepped "
                                   << steps.worst_step_rad << " rad, allowed " << steps.allowed_rad;
  EXPECT_EQ(second->WaitForExit(30s), 0);
}

TEST_F(SystemSafetyTest, AnEmergencyStopLatchesUntilReset) {
  ASSERT_NO_FATAL_FAILURE(StartRobotOn(1, "sys-estop"));
  auto station = StartStation(
      domain_, robot_id_,
      {"--fruits", "3", "--auto-start", "--duration", "12", "--config", NoPickStationConfig(),
       "--commands", "1:e-stop,3:ready,3.2:tracking-on,5:reset,6:ready"});
  const auto stopped = Status(Stopped, 90s);
  ASSERT_TRUE(stopped.has_value()) << "the robot never reported the e-stop";

  // The joints stop and stay stopped while ready and tracking-on are refused.
  const auto still = JointsBetween(stopped->time_us + kSecondUs, stopped->time_us + 3 * kSecondUs);
  ASSERT_GE(still.size(), 10u);
  EXPECT_LT(MaxAbsVelocity(still), kStillRadS);
  EXPECT_LT(MaxDrift(still), kStillRad);

  const auto released = Status([](const auto& s) { return !s.estop_latched; }, 20s);
  ASSERT_TRUE(released.has_value()) << "reset did not release the e-stop";
  EXPECT_EQ(released->mode, handpick_MODE_IDLE);
  for (const handpick_RobotStatus& s : observer_->Statuses(robot_id_)) {
    if (s.time_us < stopped->time_us || s.time_us >= released->time_us) continue;
    EXPECT_TRUE(Stopped(s)) << "status " << s.seq << " left the e-stop before the reset (mode "
                            << s.mode << ")";
  }
  const auto refusals = observer_->Faults(robot_id_, stopped->time_us);
  int refused = 0;
  for (const handpick_Fault& f : refusals) {
    if (f.code == handpick_FAULT_COMMAND_REFUSED && f.time_us < released->time_us) ++refused;
  }
  EXPECT_EQ(refused, 2) << "ready and tracking-on should both have been refused";
  // After the reset the same command works again.
  EXPECT_TRUE(Status([](const auto& s) { return s.mode == handpick_MODE_PICKING_READY; }, 20s))
      << "ready after the reset was not applied";
  EXPECT_EQ(station->WaitForExit(60s), 0);
}

TEST_F(SystemSafetyTest, MalformedTargetsAreRefusedWithFaultsAndNoMotion) {
  ASSERT_NO_FATAL_FAILURE(StartRobotOn(2, "sys-bad"));
  ChildProcess injector(TargetInjectorProgram(), WithDds({"--robot-id", robot_id_}, domain_));
  ASSERT_TRUE(injector.WaitForLine("tracking", 90s)) << injector.output();
  const std::int64_t tracking_us = dds::WallClockMicros();

  std::uint64_t expected = 0;
  for (const BadTarget kind : kBadTargets) {
    // Another robot's targets never reach this robot's intake: not counted, not a fault.
    if (kind != BadTarget::kWrongRobot) ++expected;
    const std::string want =
        std::string(BadTargetName(kind)) + " rejected_total=" + std::to_string(expected);
    EXPECT_EQ(injector.ReadLine(60s).value_or("<none>"), want);
  }
  const std::int64_t bad_end_us = dds::WallClockMicros();
  ASSERT_TRUE(injector.WaitForLine("valid", 30s)) << injector.output();
  const std::int64_t valid_end_us = dds::WallClockMicros();

  EXPECT_LT(MaxDrift(observer_->JointStates(robot_id_, tracking_us, bad_end_us)), kStillRad)
      << "a malformed target moved the arm";
  const auto fault = observer_->WaitForFault(
      robot_id_, tracking_us,
      [](const handpick_Fault& f) { return f.code == handpick_FAULT_BAD_TARGET; }, 10s);
  ASSERT_TRUE(fault.has_value()) << "no FAULT_BAD_TARGET was published";
  EXPECT_NE(std::string(dds::TextOf(fault->text)).find("non-finite"), std::string::npos)
      << dds::TextOf(fault->text);
  const auto status = observer_->LatestStatus(robot_id_);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->last_fault, handpick_FAULT_BAD_TARGET);
  // Control: the same position sent as a valid target moves the arm, so the bad ones would have.
  EXPECT_GT(MaxDrift(observer_->JointStates(robot_id_, bad_end_us, valid_end_us)), 0.05)
      << "the valid target did not move the arm either: the check above proves nothing";
  EXPECT_TRUE(injector.WaitForLine("done", 30s));
  EXPECT_EQ(injector.WaitForExit(30s), 0);
}

// The fastest a joint's goal moved (deg/s) over any 100 ms of `states`.
double PeakGoalSpeedDegS(const std::vector<handpick_JointState>& states, int joint) {
  double peak = 0;
  for (std::size_t a = 0, b = 0; b < states.size(); ++b) {
    while (states[b].time_us - states[a].time_us > 100'000) ++a;
    const double dt_s = static_cast<double>(states[b].time_us - states[a].time_us) / kSecondUs;
    if (dt_s < 0.08) continue;
    const double moved = states[b].joints[joint].goal_rad - states[a].joints[joint].goal_rad;
    peak = std::max(peak, std::abs(moved) * 180 / M_PI / dt_s);
  }
  return peak;
}

// Engaging without a jump across real processes: a first target 45° of waist from the ready
// point, beyond motion.engage_distance_deg (15°), is approached at motion.engage_speed_scale
// (20 % of 90°/s) and said so, then followed at the set speed.
constexpr handpick_Vec3 kFarFromReadyM = {0.34 * M_SQRT1_2, 0.34 * M_SQRT1_2, 0.09};

// Brings the robot to tracking through a target injector, then streams kFarFromReadyM for
// `duration`; *from_us is when the stream began.
void StreamFarTarget(std::uint32_t domain, const std::string& robot_id,
                     std::chrono::milliseconds duration, std::int64_t* from_us) {
  dds::DdsFlags flags = handpick::testing::LoopbackFlags(domain);
  flags.robot_id = robot_id;
  TargetInjector injector(flags, 50);
  injector.set_valid_position(kFarFromReadyM);
  ASSERT_TRUE(injector.BringToTracking(60s));
  *from_us = dds::WallClockMicros();
  injector.StreamValid(duration);
}

TEST_F(SystemSafetyTest, AFarFirstTargetIsApproachedSlowlyAndSaidSo) {
  ASSERT_NO_FATAL_FAILURE(StartRobotOn(3, "sys-engage"));
  std::int64_t from_us = 0;
  ASSERT_NO_FATAL_FAILURE(StreamFarTarget(domain_, robot_id_, 3s, &from_us));
  const auto notice = observer_->WaitForFault(
      robot_id_, from_us,
      [](const handpick_Fault& f) {
        return std::string(dds::TextOf(f.text)).find("approaching at 20 % speed") !=
               std::string::npos;
      },
      5s);
  ASSERT_TRUE(notice.has_value()) << "the slow approach was not reported";
  EXPECT_NE(std::string(dds::TextOf(notice->text)).find("(waist)"), std::string::npos)
      << dds::TextOf(notice->text);
  const auto engaged = observer_->WaitForFault(
      robot_id_, from_us,
      [](const handpick_Fault& f) {
        return std::string(dds::TextOf(f.text)).find("engaged") != std::string::npos;
      },
      5s);
  ASSERT_TRUE(engaged.has_value()) << "the arm never came within the engage distance";
  const auto approach = observer_->JointStates(robot_id_, from_us, engaged->time_us);
  ASSERT_GE(approach.size(), 5u);
  const double approach_peak = PeakGoalSpeedDegS(approach, 0);
  const double after_peak =
      PeakGoalSpeedDegS(observer_->JointStates(robot_id_, engaged->time_us), 0);
  std::cout << "[figure] far target: waist goal at most " << approach_peak
            << " deg/s while approaching (limit 18), " << after_peak << " deg/s once engaged"
            << std::endl;
  EXPECT_LT(approach_peak, 18 * 1.15) << "the far target was approached faster than configured";
  EXPECT_GT(approach_peak, 18 * 0.5) << "the arm did not approach at all";
}

TEST_F(SystemSafetyTest, ConfiguredToRefuseAFarFirstTargetTheRobotHoldsAndSaysWhy) {
  const auto config =
      WriteTestFile("engage-refuse.pbtxt",
                    "control { status_rate_hz: 10 }\n"
                    "motion { default_speed_scale: 1 engage_far: ENGAGE_REFUSE }\n");
  ASSERT_NO_FATAL_FAILURE(StartRobotOn(4, "sys-refuse", config));
  std::int64_t from_us = 0;
  ASSERT_NO_FATAL_FAILURE(StreamFarTarget(domain_, robot_id_, 1500ms, &from_us));
  const auto refused = observer_->WaitForFault(
      robot_id_, from_us,
      [](const handpick_Fault& f) { return f.code == handpick_FAULT_COMMAND_REFUSED; }, 5s);
  ASSERT_TRUE(refused.has_value()) << "the far target was not refused";
  EXPECT_NE(std::string(dds::TextOf(refused->text))
                .find("tracking refused: target 45 deg from the arm (waist"),
            std::string::npos)
      << dds::TextOf(refused->text);
  EXPECT_TRUE(Status([](const auto& s) { return !s.tracking_on; }, 5s))
      << "tracking stayed on after the refusal";
  EXPECT_LT(MaxDrift(observer_->JointStates(robot_id_, from_us)), kStillRad)
      << "the arm moved toward a refused target";
}

}  // namespace
}  // namespace handpick::system_testing
