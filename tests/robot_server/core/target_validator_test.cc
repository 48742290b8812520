// Every rule of target intake, each alone.
#include "robot_server/core/target_validator.h"

#include <gtest/gtest.h>

#include <limits>

#include "shared/dds/session_history.h"

namespace handpick::robot {
namespace {

constexpr std::uint32_t kWire = 3;

class TargetValidatorTest : public ::testing::Test {
 protected:
  TargetValidatorTest() : validator_("arm1", kWire, Workspace(), 500) {}

  static config::WorkspaceLimitsConfig Workspace() {
    config::WorkspaceLimitsConfig w;  // proto defaults: 0.24–0.44 m, −0.09–0.27 m, 30–150°, 5 mm
    return w;
  }

  TargetSample Good(std::uint64_t seq, std::int64_t t_us = 0) const {
    TargetSample s;
    s.robot_id = "arm1";
    s.wire_version = kWire;
    s.session_id = 1;
    s.sequence = seq;
    s.source_time_us = t_us == 0 ? static_cast<std::int64_t>(seq) * 10'000 : t_us;
    s.capture_mono_us = s.send_mono_us = 5'000'000 + s.source_time_us;
    s.position_m = {0.0, 0.34, 0.09};
    s.hand_present = true;
    return s;
  }

  TargetValidator validator_;
};

TEST_F(TargetValidatorTest, AcceptsAGoodTarget) {
  EXPECT_EQ(validator_.Check(Good(1)), TargetVerdict::kAccept);
  EXPECT_EQ(validator_.Check(Good(2)), TargetVerdict::kAccept);
}

TEST_F(TargetValidatorTest, RefusesAnotherRobotsTarget) {
  TargetSample s = Good(1);
  s.robot_id = "arm2";
  EXPECT_EQ(validator_.Check(s), TargetVerdict::kWrongRobot);
  EXPECT_FALSE(IsFaultVerdict(TargetVerdict::kWrongRobot));
}

TEST_F(TargetValidatorTest, RefusesAnIncompatibleWireVersion) {
  TargetSample s = Good(1);
  s.wire_version = kWire + 1;
  EXPECT_EQ(validator_.Check(s), TargetVerdict::kWireVersion);
}

TEST_F(TargetValidatorTest, RefusesEveryNonFiniteField) {
  const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  std::uint64_t seq = 1;
  for (double bad : values) {
    for (int field = 0; field < 5; ++field) {
      TargetSample s = Good(seq++);
      if (field < 3) s.position_m[field] = bad;
      if (field == 3) s.approach_pitch_rad = bad;
      if (field == 4) s.wrist_twist_rad = bad;
      EXPECT_EQ(validator_.Check(s), TargetVerdict::kNotFinite) << "field " << field;
    }
  }
}

TEST_F(TargetValidatorTest, RefusesDuplicateAndOlderSequences) {
  ASSERT_EQ(validator_.Check(Good(5)), TargetVerdict::kAccept);
  EXPECT_EQ(validator_.Check(Good(5)), TargetVerdict::kDuplicate);
  EXPECT_EQ(validator_.Check(Good(4)), TargetVerdict::kOutOfOrder);
  EXPECT_EQ(validator_.Check(Good(6)), TargetVerdict::kAccept);
}

TEST_F(TargetValidatorTest, RefusesAStaleTimestamp) {
  ASSERT_EQ(validator_.Check(Good(1, 10'000'000)), TargetVerdict::kAccept);
  EXPECT_EQ(validator_.Check(Good(2, 10'000'000 - 600'000)), TargetVerdict::kStale);
  EXPECT_EQ(validator_.Check(Good(3, 10'000'000 - 400'000)), TargetVerdict::kAccept);
}

TEST_F(TargetValidatorTest, RefusesPointsOutsideEachWorkspaceBound) {
  const Eigen::Vector3d outside[] = {
      {0.0, 0.10, 0.09},    // radius too small
      {0.0, 0.50, 0.09},    // radius too large
      {0.0, 0.34, -0.20},   // too low
      {0.0, 0.34, 0.40},    // too high
      {0.34, 0.15, 0.09},   // waist angle 23.8°, below 30°
      {-0.34, 0.15, 0.09},  // waist angle 156.2°, above 150°
      {0.0, 0.446, 0.09},   // radius beyond the 5 mm tolerance
  };
  std::uint64_t seq = 1;
  for (const auto& p : outside) {
    TargetSample s = Good(seq++);
    s.position_m = p;
    EXPECT_EQ(validator_.Check(s), TargetVerdict::kOutsideWorkspace) << p.transpose();
  }
}

TEST_F(TargetValidatorTest, AcceptsClampedEdgeTargetsWithinTheTolerance) {
  TargetSample s = Good(1);
  s.position_m = {0.0, 0.444, 0.274};
  EXPECT_EQ(validator_.Check(s), TargetVerdict::kAccept);
}

TEST_F(TargetValidatorTest, NoHandAdvancesTheSequenceWithoutATarget) {
  TargetSample s = Good(1);
  s.hand_present = false;
  s.position_m.setConstant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(validator_.Check(s), TargetVerdict::kNoHand);
  EXPECT_EQ(validator_.Check(Good(1)), TargetVerdict::kDuplicate);
}

TEST_F(TargetValidatorTest, ARestartedStationStartsANewSequence) {
  ASSERT_EQ(validator_.Check(Good(100, 50'000'000)), TargetVerdict::kAccept);
  TargetSample restarted = Good(1, 10'000);  // a new station: seq and source clock from the start
  restarted.session_id = 2;
  EXPECT_EQ(validator_.Check(restarted), TargetVerdict::kAccept);
  TargetSample old_station = Good(101, 50'010'000);
  old_station.session_id = 1;
  EXPECT_EQ(validator_.Check(old_station), TargetVerdict::kOldSession);
}

// Session ids are random per start: a smaller id is just another new session.
TEST_F(TargetValidatorTest, ARestartedStationWithASmallerSessionIdIsFollowed) {
  TargetSample first = Good(100, 50'000'000);
  first.session_id = 9'000;
  ASSERT_EQ(validator_.Check(first), TargetVerdict::kAccept);
  TargetSample restarted = Good(1, 10'000);
  restarted.session_id = 12;
  EXPECT_EQ(validator_.Check(restarted), TargetVerdict::kAccept);
  TargetSample late_old = Good(101, 50'010'000);
  late_old.session_id = 9'000;
  EXPECT_EQ(validator_.Check(late_old), TargetVerdict::kOldSession);
}

// A stream delayed in order (Wi-Fi buffering, then a burst) passes every sequence and source
// clock rule; its age on the robot's clock is what refuses it, with or without a hand.
TEST_F(TargetValidatorTest, ATargetOlderThanTheMaximumAgeIsLateEvenInOrder) {
  TargetSample fresh = Good(1);
  fresh.age_us = 499'000;
  EXPECT_EQ(validator_.Check(fresh), TargetVerdict::kAccept);
  TargetSample late = Good(2);
  late.age_us = 501'000;
  EXPECT_EQ(validator_.Check(late), TargetVerdict::kLate);
  late.hand_present = false;
  EXPECT_EQ(validator_.Check(late), TargetVerdict::kLate);
  TargetSample unknown_age = Good(3);  // before the first clock exchange: judged by the rest
  EXPECT_EQ(validator_.Check(unknown_age), TargetVerdict::kAccept);
  TargetSample unstamped = Good(4);  // every station stamps its targets since wire version 3
  unstamped.send_mono_us = 0;
  EXPECT_EQ(validator_.Check(unstamped), TargetVerdict::kImplausible);
  EXPECT_TRUE(IsFaultVerdict(TargetVerdict::kLate));
}

// Random session ids stay inside the range the robot takes as plausible, and are never 0.
TEST(SessionIds, ANewSessionIdIsAlwaysPlausible) {
  for (int i = 0; i < 10'000; ++i) {
    const std::uint64_t id = dds::NewSessionId();
    ASSERT_TRUE(IsPlausibleStamp(id, 1, 0)) << id;
  }
  EXPECT_FALSE(IsPlausibleStamp(0, 1, 0)) << "session 0 is no station's";
}

TEST(TargetVerdictNames, EveryVerdictHasText) {
  for (int v = 0; v <= static_cast<int>(TargetVerdict::kImplausible); ++v) {
    EXPECT_NE(TargetVerdictName(static_cast<TargetVerdict>(v)), "unknown");
  }
}

}  // namespace
}  // namespace handpick::robot
