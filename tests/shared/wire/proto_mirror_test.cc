// DDS <-> protobuf mirror conversions keep every field, and the proto enums carry the IDL names.
#include "shared/wire/proto_mirror.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <type_traits>
#include <vector>

#include "shared/dds/text_field.h"
#include "shared/wire/wire_topics.h"
#include "tests/hardening/wire_numeric_fields.h"

namespace handpick::wire {
namespace {

using namespace handpick::telemetry;  // the mirrors' messages and enums

// A sample with every byte zero, padding included, so memcmp compares fields only.
template <class T>
T Zeroed() {
  T sample;
  std::memset(&sample, 0, sizeof(T));
  return sample;
}

// FromProto(ToProto(x)) == x byte for byte (the samples are zero-initialised, so padding too).
template <class T>
void ExpectRoundTrip(const T& original) {
  T back;
  FromProto(ToProto(original), &back);
  EXPECT_EQ(std::memcmp(&original, &back, sizeof(T)), 0);
}

// Every number of `T` (found in Cyclone's type description, so a field added to the IDL is in
// the list) set to a value of its own survives ToProto and FromProto: the protobuf mirror
// cannot lose a new field silently.
template <class T>
void ExpectEveryNumberMirrored(const dds_topic_descriptor_t& type, const char* name) {
  const std::vector<hardening::NumericField> fields = hardening::NumericFieldsOf(type);
  ASSERT_FALSE(fields.empty()) << name;
  T original = Zeroed<T>();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto n = static_cast<std::int64_t>(i);
    hardening::WriteBadValue(&original, fields[i],
                             {"distinct", 0.5 + static_cast<double>(n), 1'000 + n,
                              static_cast<std::uint64_t>(2'000 + n)});
  }
  if constexpr (std::is_same_v<T, handpick_RobotStatus>) {
    original.self_check_count = handpick_SELF_CHECK_ITEMS_MAX;  // only valid items are kept
  }
  T back;
  FromProto(ToProto(original), &back);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto* a = reinterpret_cast<const unsigned char*>(&original) + fields[i].offset;
    const auto* b = reinterpret_cast<const unsigned char*>(&back) + fields[i].offset;
    EXPECT_EQ(std::memcmp(a, b, fields[i].size), 0)
        << name << ": numeric field " << i << " of " << fields.size() << " ("
        << hardening::KindName(fields[i]) << " at byte " << fields[i].offset
        << ") is lost by the protobuf mirror (shared/telemetry)";
  }
}

// Every row of the topic table, so a new topic is checked without an edit here.
TEST(ProtoMirror, EveryNumericFieldOfEveryTopicSurvivesTheMirror) {
#define HANDPICK_EXPECT_MIRRORED(id, c_type, dds_name, role, mirror) \
  ExpectEveryNumberMirrored<c_type>(c_type##_desc, #mirror);
  HANDPICK_WIRE_TOPICS(HANDPICK_EXPECT_MIRRORED)
#undef HANDPICK_EXPECT_MIRRORED
}

TEST(ProtoMirror, JointStateKeepsEveryServoField) {
  auto state = Zeroed<handpick_JointState>();
  dds::SetText(state.robot_id, "arm1");
  state.wire_version = 2;
  state.seq = 77;
  state.time_us = 1'700'000'000'000'000;
  for (int i = 0; i < 4; ++i) {
    state.joints[i] = {0.1 * i, 0.2 * i, -0.3, 41.5, 12.1, 0.05 * i, static_cast<unsigned>(i),
                       i == 2};
  }
  state.tools[1].position_rad = 0.7;
  state.cutter_on = true;
  state.applied_target_seq = 55;
  state.applied_target_capture_time_us = 123;
  state.goal_write_time_us = 456;
  state.mono_us = 1'001;
  state.echo_station_mono_us = 1'002;
  state.echo_receive_mono_us = 1'003;
  state.applied_target_capture_mono_us = 1'004;
  state.goal_write_mono_us = 1'005;
  state.applied_target_latency_us = 1'006;
  state.latency_uncertainty_us = 1'007;
  const JointState proto = ToProto(state);
  EXPECT_EQ(proto.robot_id(), "arm1");
  ASSERT_EQ(proto.joints_size(), 4);
  ASSERT_EQ(proto.tools_size(), 2);
  EXPECT_DOUBLE_EQ(proto.joints(3).position_rad(), 0.3);
  EXPECT_TRUE(proto.joints(2).stale());
  EXPECT_EQ(proto.joints(3).error_flags(), 3u);
  EXPECT_DOUBLE_EQ(proto.tools(1).position_rad(), 0.7);
  handpick_JointState back;
  FromProto(proto, &back);
  EXPECT_EQ(std::memcmp(&back, &state, sizeof(state)), 0);
}

TEST(ProtoMirror, RobotStatusKeepsOnlyValidSelfCheckItems) {
  auto status = Zeroed<handpick_RobotStatus>();
  dds::SetText(status.robot_id, "orchard-3-left");
  status.mode = handpick_MODE_HARVESTING;
  status.harvest_phase = handpick_PHASE_TWIST;
  status.operator_link = handpick_LINK_LOST;
  status.self_check_count = 2;
  dds::SetText(status.self_check[0].name, "communication");
  status.self_check[1].result = handpick_CHECK_FAILED;
  dds::SetText(status.self_check[1].detail, "joint 2 silent");
  dds::SetText(status.self_check[5].name, "garbage beyond the count");
  status.servo_timeouts = 9;
  status.targets_late = 4;
  const RobotStatus proto = ToProto(status);
  ASSERT_EQ(proto.self_check_size(), 2);
  EXPECT_EQ(proto.self_check(1).detail(), "joint 2 silent");
  EXPECT_EQ(proto.mode(), MODE_HARVESTING);
  EXPECT_EQ(proto.harvest_phase(), PHASE_TWIST);
  EXPECT_EQ(proto.servo_timeouts(), 9u);
  EXPECT_EQ(proto.targets_late(), 4u);
  handpick_RobotStatus back;
  FromProto(proto, &back);
  EXPECT_EQ(back.self_check_count, 2u);
  EXPECT_EQ(dds::TextOf(back.self_check[5].name), "");
  EXPECT_EQ(dds::TextOf(back.robot_id), "orchard-3-left");
}

TEST(ProtoMirror, EveryTypeSurvivesAProtobufRoundTrip) {
  auto pose = Zeroed<handpick_TargetPose>();
  dds::SetText(pose.robot_id, "arm1");
  pose.seq = 5;
  pose.position_m = {0.1, 0.2, 0.3};
  pose.hand_present = true;
  pose.hand_frame_id = -4;
  pose.capture_mono_us = 11;
  pose.send_mono_us = 12;
  pose.echo_robot_mono_us = 13;
  pose.echo_receive_mono_us = 14;
  ExpectRoundTrip(pose);

  auto frame = Zeroed<handpick_HandFrameSample>();
  dds::SetText(frame.robot_id, "arm1");
  frame.fingertips_mm[4] = {1, 2, 3};
  frame.gesture = handpick_GESTURE_DOUBLE_TAP;
  frame.pinch_strength = 0.25;
  ExpectRoundTrip(frame);

  auto fault = Zeroed<handpick_Fault>();
  dds::SetText(fault.robot_id, "arm1");
  dds::SetText(fault.text, "servo 2 did not answer; check the cable");
  fault.code = handpick_FAULT_SERVO_TIMEOUT;
  fault.joint_index = -1;
  fault.session_id = 31;
  ExpectRoundTrip(fault);

  auto gesture = Zeroed<handpick_GestureEvent>();
  dds::SetText(gesture.station_id, "station-a");
  gesture.session_id = 1'700'000'000'000'000;
  gesture.seq = 12;
  gesture.kind = handpick_GESTURE_HARVEST;
  gesture.time_us = 99;
  gesture.position_m = {-0.1, 0.25, 0.5};
  ExpectRoundTrip(gesture);

  auto command = Zeroed<handpick_OperatorCommand>();
  dds::SetText(command.robot_id, "arm2");
  command.kind = handpick_CMD_REARM;
  command.speed_fraction = 0.75;
  command.harvest_gesture = handpick_GESTURE_TAP;
  ExpectRoundTrip(command);

  auto event = Zeroed<handpick_HarvestEvent>();
  event.pick_number = 3;
  event.phase = handpick_PHASE_CUT;
  event.outcome = handpick_OUTCOME_TIMEOUT;
  event.duration_us = 1500;
  dds::SetText(event.reason, "cutter timed out");
  event.session_id = 32;
  ExpectRoundTrip(event);
}

TEST(ProtoMirror, OperatorCommandAndGestureCarryStationAndKinds) {
  auto command = Zeroed<handpick_OperatorCommand>();
  dds::SetText(command.station_id, "bench-pc");
  command.kind = handpick_CMD_SET_SPEED;
  command.speed_fraction = 0.4;
  command.harvest_gesture = handpick_GESTURE_PINCH;
  const OperatorCommand proto = ToProto(command);
  EXPECT_EQ(proto.station_id(), "bench-pc");
  EXPECT_EQ(proto.kind(), CMD_SET_SPEED);
  EXPECT_EQ(proto.harvest_gesture(), GESTURE_PINCH);
  auto event = Zeroed<handpick_HarvestEvent>();
  dds::SetText(event.reason, "fruit slipped");
  event.outcome = handpick_OUTCOME_ABORTED;
  EXPECT_EQ(ToProto(event).reason(), "fruit slipped");
  EXPECT_EQ(ToProto(event).outcome(), OUTCOME_ABORTED);
}

// Every `enum Name { A, B, ... };` of idl/*.idl with its values in order (comments removed).
std::map<std::string, std::vector<std::string>> IdlEnums() {
  std::map<std::string, std::vector<std::string>> enums;
  const std::filesystem::path idl =
      std::filesystem::path(std::getenv("HANDPICK_SOURCE_DIR")) / "idl";
  for (const auto& entry : std::filesystem::directory_iterator(idl)) {
    std::ifstream file(entry.path());
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    text = std::regex_replace(text, std::regex("//[^\n]*"), "");
    const std::regex enum_block("enum\\s+(\\w+)\\s*\\{([^}]*)\\}");
    for (std::sregex_iterator it(text.begin(), text.end(), enum_block), end; it != end; ++it) {
      const std::string body = (*it)[2];
      const std::regex name("\\w+");
      auto& values = enums[(*it)[1]];
      for (std::sregex_iterator v(body.begin(), body.end(), name), done; v != done; ++v) {
        values.push_back(v->str());
      }
    }
  }
  return enums;
}

// Each proto enum has exactly the IDL's values, names and numbers (the IDL is the contract).
TEST(ProtoMirror, ProtoEnumsMirrorTheIdlNames) {
  ASSERT_NE(std::getenv("HANDPICK_SOURCE_DIR"), nullptr) << "run through ctest";
  const auto enums = IdlEnums();
  ASSERT_GE(enums.size(), 9u);
  for (const auto& [name, values] : enums) {
    const auto* proto = google::protobuf::DescriptorPool::generated_pool()->FindEnumTypeByName(
        "handpick.telemetry." + name);
    ASSERT_NE(proto, nullptr) << "IDL enum " << name << " has no proto mirror";
    ASSERT_EQ(proto->value_count(), static_cast<int>(values.size())) << name;
    for (int i = 0; i < proto->value_count(); ++i) {
      EXPECT_EQ(proto->FindValueByNumber(i)->name(), values[static_cast<std::size_t>(i)])
          << name << " value " << i;
    }
  }
}

}  // namespace
}  // namespace handpick::wire
