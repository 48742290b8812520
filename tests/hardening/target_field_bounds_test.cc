// Every numeric field of every sample the robot takes in, tried with NaN, ±inf, huge and
// negative values against the robot's intake checks (pure functions, no DDS): a bad value in
// any field of a target is refused as a fault and leaves no trace in the intake's history.
#include <gtest/gtest.h>

#include <optional>
#include <set>

#include "robot_server/core/robot_controller.h"
#include "robot_server/core/target_validator.h"
#include "robot_server/server/wire_conversion.h"
#include "shared/config/config_loader.h"
#include "shared/dds/wire_version.h"
#include "tests/hardening/incoming_field_names.h"
#include "tests/hardening/wire_numeric_fields.h"

namespace handpick::hardening {
namespace {

void ExpectEveryFieldNamed(const dds_topic_descriptor_t& type, std::span<const NamedOffset> table) {
  const auto fields = NumericFieldsOf(type);
  std::set<std::size_t> offsets;
  for (const NumericField& field : fields) {
    offsets.insert(field.offset);
    EXPECT_NE(NameOf(table, field), "")
        << type.m_typename << ": the numeric field at offset " << field.offset << " ("
        << KindName(field) << ") is not in incoming_field_names.h; add it so it is tried";
  }
  for (const NamedOffset& entry : table) {
    EXPECT_EQ(offsets.count(entry.offset), 1u)
        << type.m_typename << "." << entry.name << " is no numeric field of the IDL type";
  }
}

TEST(IncomingFieldTableTest, NamesExactlyTheNumericFieldsOfEachIncomingType) {
  ExpectEveryFieldNamed(handpick_TargetPose_desc, kTargetPoseNumbers);
  ExpectEveryFieldNamed(handpick_OperatorCommand_desc, kOperatorCommandNumbers);
  ExpectEveryFieldNamed(handpick_GestureEvent_desc, kGestureEventNumbers);
  // The walk finds nested members too: Vec3 has three doubles.
  EXPECT_EQ(NumericFieldsOf(handpick_TargetPose_desc).size(), 16u);
}

class TargetFieldBoundsTest : public ::testing::Test {
 protected:
  TargetFieldBoundsTest()
      : config_(config::LoadRobotConfig(std::nullopt)),
        validator_(config_.robot_id(), dds::kWireVersion, config_.workspace(),
                   config_.safety().max_target_age_ms()) {}

  // A target the intake accepts: inside the default workspace, the next sequence number.
  handpick_TargetPose Good() {
    auto pose = dds::MakeSample<handpick_TargetPose>(config_.robot_id());
    pose.session_id = 1'700'000'000'000'000;
    pose.seq = ++seq_;
    pose.source_time_us = 1'000'000 + 10'000 * static_cast<std::int64_t>(seq_);
    pose.capture_time_us = pose.send_time_us = 1'700'000'000'000'000 + pose.source_time_us;
    pose.capture_mono_us = pose.send_mono_us = 5'000'000 + pose.source_time_us;
    pose.position_m = {0.10, 0.30, 0.15};
    pose.hand_present = true;
    pose.hand_frame_id = static_cast<std::int64_t>(seq_);
    return pose;
  }

  config::RobotConfig config_;
  robot::TargetValidator validator_;
  std::uint64_t seq_ = 0;
};

TEST_F(TargetFieldBoundsTest, RefusesEveryBadValueInEveryNumericFieldAsAFault) {
  int tried = 0;
  for (const NumericField& field : NumericFieldsOf(handpick_TargetPose_desc)) {
    for (const BadValue& bad : BadValuesFor(field.kind)) {
      handpick_TargetPose pose = Good();
      WriteBadValue(&pose, field, bad);
      const auto verdict = validator_.Check(robot::ToTargetSample(pose));
      const std::string what = NameOf(kTargetPoseNumbers, field) + " = " + bad.label;
      EXPECT_NE(verdict, robot::TargetVerdict::kAccept) << what;
      EXPECT_TRUE(robot::IsFaultVerdict(verdict))
          << what << ": " << robot::TargetVerdictName(verdict);
      // The refused sample must not poison the history: the next good one is accepted.
      EXPECT_EQ(validator_.Check(robot::ToTargetSample(Good())), robot::TargetVerdict::kAccept)
          << "after " << what;
      ++tried;
    }
  }
  EXPECT_EQ(tried, 3 * 1 + 8 * 3 + 5 * 5);  // uint32/64 fields, int64 fields, doubles
}

TEST_F(TargetFieldBoundsTest, AcceptsTheEdgesOfThePlausibleRanges) {
  handpick_TargetPose pose = Good();
  pose.approach_pitch_rad = -3.14159;
  pose.wrist_twist_rad = 3.14159;
  pose.hand_frame_id = 0;
  EXPECT_EQ(validator_.Check(robot::ToTargetSample(pose)), robot::TargetVerdict::kAccept);
  pose = Good();
  pose.approach_pitch_rad = 3.2;  // just beyond π
  EXPECT_EQ(validator_.Check(robot::ToTargetSample(pose)), robot::TargetVerdict::kImplausible);
}

TEST_F(TargetFieldBoundsTest, RefusesEveryBadSpeedFractionOfASpeedCommand) {
  robot::RobotController controller(config_, dds::kWireVersion);
  controller.Start(robot::JointVector::Zero(), 0);
  const double speed_before = controller.status().speed_scale;
  for (const BadValue& bad : BadValuesFor(NumberKind::kFloat)) {
    const auto result = controller.OnCommand(robot::CommandKind::kSetSpeed, bad.as_float, 0);
    EXPECT_FALSE(result.applied) << "speed_fraction = " << bad.label;
  }
  EXPECT_FALSE(controller.OnCommand(robot::CommandKind::kSetSpeed, -0.5, 0).applied);
  EXPECT_EQ(controller.status().speed_scale, speed_before);
}

}  // namespace
}  // namespace handpick::hardening
