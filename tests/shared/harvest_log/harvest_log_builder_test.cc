#include "shared/harvest_log/harvest_log_builder.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "shared/config/config_loader.h"
#include "shared/dds/wire_version.h"

namespace handpick::harvest_log {
namespace {

class CollectingSink : public RowSink {
 public:
  void Put(const LogRow& row) override { rows.push_back(row); }
  template <typename T>
  std::vector<T> Of() const {
    std::vector<T> out;
    for (const auto& row : rows) {
      if (const auto* r = std::get_if<T>(&row)) out.push_back(*r);
    }
    return out;
  }
  std::vector<LogRow> rows;
};

constexpr std::int64_t kT0 = 1'800'000'000'000'000;
constexpr std::uint64_t kSession = 0x1234;

// The samples a robot publishes, as a script.
class RobotScript {
 public:
  explicit RobotScript(HarvestLogBuilder& builder) : builder_(builder) {
    status_ = dds::MakeSample<handpick_RobotStatus>("arm1");
    joints_ = dds::MakeSample<handpick_JointState>("arm1");
    event_ = dds::MakeSample<handpick_HarvestEvent>("arm1");
    fault_ = dds::MakeSample<handpick_Fault>("arm1");
  }
  void Status(std::int64_t t_ms, handpick_HarvestPhase phase, bool tracking,
              handpick_LinkState link = handpick_LINK_OK, std::uint64_t rejected = 0) {
    status_.time_us = kT0 + t_ms * 1000;
    status_.harvest_phase = phase;
    status_.tracking_on = tracking;
    status_.operator_link = link;
    status_.targets_rejected = rejected;
    builder_.Add(status_);
  }
  // Joint states every 10 ms over [from, to), with the given elbow load and temperature.
  void Joints(std::int64_t from_ms, std::int64_t to_ms, double elbow_load, double elbow_temp,
              bool cutter) {
    for (std::int64_t t = from_ms; t < to_ms; t += 10) {
      joints_.time_us = kT0 + t * 1000;
      joints_.joints[2].load_fraction = elbow_load;
      joints_.joints[2].temperature_c = elbow_temp;
      joints_.tools[1].temperature_c = 30;
      joints_.cutter_on = cutter;
      for (int j = 0; j < 4; ++j) joints_.joints[j].goal_rad = goals_rad[j];
      builder_.Add(joints_);
    }
  }
  void Event(std::int64_t t_ms, std::uint32_t pick, handpick_HarvestOutcome outcome,
             const char* reason = "", std::int64_t duration_ms = 0) {
    event_.time_us = kT0 + t_ms * 1000;
    event_.session_id = kSession;
    event_.pick_number = pick;
    dds::SetText(event_.station_id, "bench-1");
    dds::SetText(event_.operator_name, "Ana");
    event_.outcome = outcome;
    event_.duration_us = duration_ms * 1000;
    dds::SetText(event_.reason, reason);
    builder_.Add(event_);
  }
  void Fault(std::int64_t t_ms, handpick_FaultCode code) {
    fault_.time_us = kT0 + t_ms * 1000;
    fault_.session_id = kSession;
    fault_.seq += 1;
    fault_.code = code;
    fault_.severity = handpick_SEVERITY_ERROR;
    fault_.active = true;
    fault_.joint_index = 2;
    dds::SetText(fault_.text, "elbow: servo overheat");
    builder_.Add(fault_);
  }

  // The joint goals the next joint states carry (a reachable pose of the default arm).
  std::array<double, 4> goals_rad{0.2, 0.8, -1.1, 0.3};

 private:
  HarvestLogBuilder& builder_;
  handpick_RobotStatus status_;
  handpick_JointState joints_;
  handpick_HarvestEvent event_;
  handpick_Fault fault_;
};

TEST(HarvestLogBuilderTest, APickRowHasItsPhasesCutterTimePeaksAndFaults) {
  CollectingSink sink;
  HarvestLogBuilder builder(sink);
  RobotScript robot(builder);
  robot.Status(0, handpick_PHASE_IDLE, true);
  robot.Event(0, 1, handpick_OUTCOME_STARTED);  // opens the session too
  robot.Joints(0, 1000, 0.1, 40, false);        // tracking: 1 s
  robot.Event(1000, 1, handpick_OUTCOME_STARTED);
  robot.Status(1000, handpick_PHASE_GRIP, true);
  robot.Joints(1000, 1400, -0.6, 45, false);
  robot.Status(1400, handpick_PHASE_CUT, true);
  robot.Joints(1400, 2000, 0.2, 47, true);  // cutter on for 600 ms
  robot.Fault(1500, handpick_FAULT_SERVO_OVER_TEMPERATURE);
  robot.Status(2000, handpick_PHASE_TWIST, true);
  robot.Joints(2000, 2500, 0.2, 46, false);
  robot.Status(2500, handpick_PHASE_RETURN, true);
  robot.Joints(2500, 3000, 0.2, 46, false);
  robot.Event(3000, 1, handpick_OUTCOME_COMPLETED, "", 2000);
  robot.Status(3000, handpick_PHASE_IDLE, true);

  const auto picks = sink.Of<PickRow>();
  EXPECT_FALSE(picks[0].joints_known) << "no joint state came before the first start";
  // The first STARTED had no end: it is logged as interrupted when the next one starts.
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_EQ(View(picks[0].outcome), "OUTCOME_INTERRUPTED");
  const PickRow& pick = picks[1];
  EXPECT_EQ(View(pick.outcome), "OUTCOME_COMPLETED");
  EXPECT_EQ(View(pick.reason), "");
  EXPECT_EQ(pick.session_id, kSession);
  EXPECT_EQ(View(pick.station_id), "bench-1");
  EXPECT_EQ(View(pick.operator_name), "Ana");
  EXPECT_EQ(pick.start_us, kT0 + 1'000'000);
  EXPECT_EQ(pick.end_us, kT0 + 3'000'000);
  EXPECT_DOUBLE_EQ(pick.phase_ms[0], 400);    // grip
  EXPECT_DOUBLE_EQ(pick.phase_ms[1], 600);    // cut
  EXPECT_DOUBLE_EQ(pick.phase_ms[2], 500);    // twist
  EXPECT_DOUBLE_EQ(pick.phase_ms[3], 0);      // retreat: not seen
  EXPECT_DOUBLE_EQ(pick.phase_ms[6], 500);    // return
  EXPECT_NEAR(pick.cutter_on_ms, 600, 10.0);  // one 10 ms step of resolution
  EXPECT_DOUBLE_EQ(pick.peak_load[2], 0.6) << "the load's magnitude";
  EXPECT_DOUBLE_EQ(pick.peak_temperature_c[2], 47);
  EXPECT_DOUBLE_EQ(pick.peak_temperature_c[5], 30) << "the gripper is servo 6";
  EXPECT_EQ(pick.faults, 1u);

  const auto faults = sink.Of<FaultRow>();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(View(faults[0].code), "FAULT_SERVO_OVER_TEMPERATURE");
  EXPECT_EQ(faults[0].pick_number, 1u);

  builder.FlushSession();
  const SessionRow session = sink.Of<SessionRow>().back();
  EXPECT_EQ(session.session_id, kSession);
  EXPECT_EQ(session.picks, 1u);
  EXPECT_EQ(session.aborted, 1u);
  EXPECT_NEAR(session.tracking_s, 0.0, 0.02) << "the open pick covered the first second";
  EXPECT_EQ(session.faults, 1u);
}

TEST(HarvestLogBuilderTest, ASessionCountsTrackingTimeLinkGapsAndRefusedTargets) {
  CollectingSink sink;
  HarvestLogBuilder builder(sink);
  RobotScript robot(builder);
  robot.Status(0, handpick_PHASE_IDLE, true, handpick_LINK_OK, 5);
  robot.Event(0, 1, handpick_OUTCOME_ABORTED, "operator link lost", 0);  // opens the session
  robot.Joints(0, 2000, 0, 40, false);
  robot.Status(2000, handpick_PHASE_IDLE, true, handpick_LINK_LOST, 9);
  robot.Joints(2000, 2700, 0, 40, false);
  robot.Status(2700, handpick_PHASE_IDLE, true, handpick_LINK_OK, 12);
  robot.Joints(2700, 4000, 0, 40, false);
  builder.FlushSession();
  const SessionRow session = sink.Of<SessionRow>().back();
  EXPECT_NEAR(session.tracking_s, 4.0, 0.02);
  EXPECT_NEAR(session.longest_link_gap_ms, 700, 1);
  EXPECT_EQ(session.targets_rejected, 7u) << "counted from the session's start";
  EXPECT_EQ(session.aborted, 1u);
  const auto picks = sink.Of<PickRow>();
  ASSERT_EQ(picks.size(), 1u);
  EXPECT_EQ(View(picks[0].reason), "operator link lost");
}

TEST(HarvestLogBuilderTest, APickKeepsTheJointGoalsAtItsStartAndTheirGripperPoint) {
  const auto arm = kinematics::ArmModel::FromConfig(config::LoadRobotConfig(std::nullopt).arm());
  CollectingSink sink;
  HarvestLogBuilder builder(sink, arm);
  RobotScript robot(builder);
  robot.Joints(0, 100, 0, 40, false);
  const std::array<double, 4> at_start = robot.goals_rad;
  robot.Event(100, 1, handpick_OUTCOME_STARTED);
  robot.goals_rad = {0, 0, 0, 0};  // the pick moves the arm; the row keeps where it began
  robot.Joints(100, 500, 0, 40, false);
  robot.Event(500, 1, handpick_OUTCOME_COMPLETED, "", 400);
  const auto picks = sink.Of<PickRow>();
  ASSERT_EQ(picks.size(), 1u);
  ASSERT_TRUE(picks[0].joints_known);
  EXPECT_EQ(picks[0].joint_goals_rad, at_start);
  ASSERT_TRUE(picks[0].target_known);
  const Eigen::Vector3d expected = arm.ForwardPosition(
      kinematics::JointVector(at_start[0], at_start[1], at_start[2], at_start[3]));
  EXPECT_NEAR(picks[0].target_m[0], expected.x(), 1e-12);
  EXPECT_NEAR(picks[0].target_m[1], expected.y(), 1e-12);
  EXPECT_NEAR(picks[0].target_m[2], expected.z(), 1e-12);
  EXPECT_GT(expected.norm(), 0.05) << "a real point, not the origin";

  CollectingSink no_arm_sink;
  HarvestLogBuilder no_arm(no_arm_sink);
  RobotScript robot2(no_arm);
  robot2.Joints(0, 100, 0, 40, false);
  robot2.Event(100, 1, handpick_OUTCOME_STARTED);
  robot2.Event(500, 1, handpick_OUTCOME_COMPLETED, "", 400);
  const auto without = no_arm_sink.Of<PickRow>();
  ASSERT_EQ(without.size(), 1u);
  EXPECT_TRUE(without[0].joints_known);
  EXPECT_FALSE(without[0].target_known) << "no arm model, no point";
}

TEST(HarvestLogBuilderTest, AnInterruptedPickReportedAfterARestartGetsARow) {
  CollectingSink sink;
  HarvestLogBuilder builder(sink);
  RobotScript robot(builder);
  robot.Event(5000, 3, handpick_OUTCOME_INTERRUPTED, "pick 3 interrupted by restart", 0);
  const auto picks = sink.Of<PickRow>();
  ASSERT_EQ(picks.size(), 1u);
  EXPECT_EQ(picks[0].pick_number, 3u);
  EXPECT_EQ(View(picks[0].outcome), "OUTCOME_INTERRUPTED");
  EXPECT_EQ(View(picks[0].reason), "pick 3 interrupted by restart");
  EXPECT_FALSE(builder.pick_open());
}

TEST(HarvestLogBuilderTest, AnOpenPickWhoseEndNeverCameIsLoggedNotDropped) {
  CollectingSink sink;
  HarvestLogBuilder builder(sink);
  RobotScript robot(builder);
  robot.Event(1000, 4, handpick_OUTCOME_STARTED);
  robot.Event(9000, 5, handpick_OUTCOME_INTERRUPTED, "pick 5 interrupted by restart", 0);
  const auto picks = sink.Of<PickRow>();
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_EQ(picks[0].pick_number, 4u);
  EXPECT_EQ(View(picks[0].outcome), "OUTCOME_INTERRUPTED");
  EXPECT_EQ(picks[1].pick_number, 5u);
}

}  // namespace
}  // namespace handpick::harvest_log
