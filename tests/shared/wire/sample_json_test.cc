// Samples -> JSON: every field under its IDL name with its value, enums by name, arrays nested.
#include "shared/wire/sample_json.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <string>

#include "shared/dds/text_field.h"

namespace handpick::wire {
namespace {

using nlohmann::json;

std::set<std::string> KeysOf(const json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

TEST(SampleJson, TargetPoseHasEveryField) {
  handpick_TargetPose s{};
  dds::SetText(s.robot_id, "arm1");
  s.wire_version = 1;
  s.seq = 42;
  s.source_time_us = 11;
  s.capture_time_us = 12;
  s.send_time_us = 13;
  s.position_m = {0.1, -0.2, 0.3};
  s.approach_pitch_rad = -0.5;
  s.wrist_twist_rad = 0.25;
  s.hand_present = true;
  s.clamped = false;
  s.hand_frame_id = 9001;
  const json j = ToJson(s);
  EXPECT_EQ(KeysOf(j),
            (std::set<std::string>{"robot_id", "wire_version", "session_id", "seq",
                                   "source_time_us", "capture_time_us", "send_time_us",
                                   "position_m", "approach_pitch_rad", "wrist_twist_rad",
                                   "hand_present", "clamped", "hand_frame_id", "capture_mono_us",
                                   "send_mono_us", "echo_robot_mono_us", "echo_receive_mono_us"}));
  EXPECT_EQ(j["robot_id"], "arm1");
  EXPECT_EQ(j["seq"], 42u);
  EXPECT_EQ(j["capture_time_us"], 12);
  EXPECT_EQ(j["position_m"], (json{{"x", 0.1}, {"y", -0.2}, {"z", 0.3}}));
  EXPECT_EQ(j["approach_pitch_rad"], -0.5);
  EXPECT_EQ(j["hand_present"], true);
  EXPECT_EQ(j["hand_frame_id"], 9001);
}

TEST(SampleJson, GestureEventAndCommandNameTheirEnums) {
  handpick_GestureEvent g{};
  dds::SetText(g.station_id, "station-a");
  g.session_id = 77;
  g.seq = 3;
  g.kind = handpick_GESTURE_DOUBLE_TAP;
  g.time_us = 5;
  const json gj = ToJson(g);
  EXPECT_EQ(KeysOf(gj),
            (std::set<std::string>{"robot_id", "wire_version", "station_id", "operator_name",
                                   "session_id", "seq", "kind", "time_us", "position_m"}));
  EXPECT_EQ(gj["kind"], "GESTURE_DOUBLE_TAP");
  EXPECT_EQ(gj["station_id"], "station-a");

  handpick_OperatorCommand c{};
  c.kind = handpick_CMD_SET_SPEED;
  c.speed_fraction = 0.75;
  c.harvest_gesture = handpick_GESTURE_PINCH;
  const json cj = ToJson(c);
  EXPECT_EQ(KeysOf(cj), (std::set<std::string>{"robot_id", "wire_version", "station_id",
                                               "operator_name", "session_id", "seq", "kind",
                                               "speed_fraction", "harvest_gesture", "time_us"}));
  EXPECT_EQ(cj["kind"], "CMD_SET_SPEED");
  EXPECT_EQ(cj["speed_fraction"], 0.75);
  EXPECT_EQ(cj["harvest_gesture"], "GESTURE_PINCH");
}

TEST(SampleJson, HandFrameNestsTheFingertips) {
  handpick_HandFrameSample s{};
  for (int i = 0; i < 5; ++i) s.fingertips_mm[i] = {double(i), double(10 * i), double(100 * i)};
  s.gesture = handpick_GESTURE_HARVEST;
  s.grab_strength = 0.5;
  const json j = ToJson(s);
  EXPECT_EQ(KeysOf(j),
            (std::set<std::string>{"robot_id", "wire_version", "frame_id", "source_time_us",
                                   "hand_present", "palm_position_mm", "palm_normal",
                                   "fingertips_mm", "grab_strength", "pinch_strength", "gesture"}));
  ASSERT_EQ(j["fingertips_mm"].size(), 5u);
  EXPECT_EQ(j["fingertips_mm"][4]["z"], 400.0);
  EXPECT_EQ(j["gesture"], "GESTURE_HARVEST");
}

TEST(SampleJson, JointStateHasJointsToolsAndTargetTimes) {
  handpick_JointState s{};
  s.seq = 8;
  for (int i = 0; i < 4; ++i) s.joints[i].position_rad = 0.1 * (i + 1);
  s.joints[2].error_flags = 0x24;
  s.joints[2].stale = true;
  s.tools[1].goal_rad = 1.5;
  s.cutter_on = true;
  s.applied_target_seq = 7;
  s.applied_target_capture_time_us = 1000;
  s.goal_write_time_us = 1600;
  const json j = ToJson(s);
  EXPECT_EQ(
      KeysOf(j),
      (std::set<std::string>{
          "robot_id", "wire_version", "seq", "time_us", "joints", "tools", "cutter_on",
          "applied_target_seq", "applied_target_capture_time_us", "goal_write_time_us", "mono_us",
          "echo_station_mono_us", "echo_receive_mono_us", "applied_target_capture_mono_us",
          "goal_write_mono_us", "applied_target_latency_us", "latency_uncertainty_us"}));
  ASSERT_EQ(j["joints"].size(), 4u);
  ASSERT_EQ(j["tools"].size(), 2u);
  EXPECT_EQ(
      KeysOf(j["joints"][0]),
      (std::set<std::string>{"position_rad", "velocity_rad_s", "load_fraction", "temperature_c",
                             "voltage_v", "goal_rad", "error_flags", "stale"}));
  EXPECT_DOUBLE_EQ(j["joints"][3]["position_rad"].get<double>(), 0.4);
  EXPECT_EQ(j["joints"][2]["error_flags"], 0x24);
  EXPECT_EQ(j["joints"][2]["stale"], true);
  EXPECT_EQ(j["tools"][1]["goal_rad"], 1.5);
  EXPECT_EQ(j["cutter_on"], true);
  EXPECT_EQ(j["goal_write_time_us"], 1600);
}

TEST(SampleJson, RobotStatusListsOnlyTheValidSelfCheckItems) {
  handpick_RobotStatus s{};
  s.mode = handpick_MODE_EMERGENCY_STOP;
  s.harvest_phase = handpick_PHASE_RETREAT;
  s.last_fault = handpick_FAULT_SERVO_OVERLOAD;
  s.operator_link = handpick_LINK_TIMED_OUT;
  s.fault_latched = true;
  s.fruit_count = 12;
  s.targets_rejected = 1234567890123ull;
  s.harvest_gesture = handpick_GESTURE_TAP;
  dds::SetText(s.self_check[0].name, "communication");
  s.self_check[0].result = handpick_CHECK_PASSED;
  dds::SetText(s.self_check[1].name, "joint_2");
  s.self_check[1].result = handpick_CHECK_FAILED;
  dds::SetText(s.self_check[1].detail, "no reply");
  dds::SetText(s.self_check[2].name, "unused slot");
  s.self_check_count = 2;
  const json j = ToJson(s);
  EXPECT_EQ(KeysOf(j), (std::set<std::string>{"robot_id",
                                              "wire_version",
                                              "seq",
                                              "time_us",
                                              "mode",
                                              "harvest_phase",
                                              "last_fault",
                                              "fault_latched",
                                              "rearm_required",
                                              "fruit_count",
                                              "picks_aborted",
                                              "targets_rejected",
                                              "targets_late",
                                              "last_pick_duration_us",
                                              "last_pick_time_us",
                                              "operator_link",
                                              "estop_latched",
                                              "tracking_on",
                                              "arm_moving",
                                              "speed_fraction",
                                              "harvest_gesture",
                                              "self_check",
                                              "self_check_count",
                                              "last_command_seq",
                                              "last_command_session_id"}));
  EXPECT_EQ(j["mode"], "MODE_EMERGENCY_STOP");
  EXPECT_EQ(j["harvest_phase"], "PHASE_RETREAT");
  EXPECT_EQ(j["last_fault"], "FAULT_SERVO_OVERLOAD");
  EXPECT_EQ(j["operator_link"], "LINK_TIMED_OUT");
  EXPECT_EQ(j["targets_rejected"], 1234567890123ull);
  ASSERT_EQ(j["self_check"].size(), 2u);
  EXPECT_EQ(j["self_check"][1],
            (json{{"name", "joint_2"}, {"result", "CHECK_FAILED"}, {"detail", "no reply"}}));
}

TEST(SampleJson, ASelfCheckCountBeyondTheArrayIsClamped) {
  handpick_RobotStatus s{};
  s.self_check_count = 1000;  // a corrupt or hostile peer
  EXPECT_EQ(ToJson(s)["self_check"].size(), std::size(s.self_check));
}

TEST(SampleJson, HarvestEventAndFault) {
  handpick_HarvestEvent h{};
  h.pick_number = 4;
  h.phase = handpick_PHASE_CUT;
  h.outcome = handpick_OUTCOME_TIMEOUT;
  h.duration_us = 2500000;
  dds::SetText(h.reason, "cutter stalled");
  const json hj = ToJson(h);
  EXPECT_EQ(KeysOf(hj), (std::set<std::string>{"robot_id", "wire_version", "pick_number", "phase",
                                               "outcome", "duration_us", "time_us", "reason",
                                               "session_id", "station_id", "operator_name"}));
  EXPECT_EQ(hj["outcome"], "OUTCOME_TIMEOUT");
  EXPECT_EQ(hj["reason"], "cutter stalled");

  handpick_Fault f{};
  f.code = handpick_FAULT_TOOL;
  f.severity = handpick_SEVERITY_CRITICAL;
  f.active = true;
  f.joint_index = -1;
  dds::SetText(f.text, "gripper driver lost");
  const json fj = ToJson(f);
  EXPECT_EQ(KeysOf(fj),
            (std::set<std::string>{"robot_id", "wire_version", "seq", "code", "severity", "active",
                                   "joint_index", "text", "time_us", "session_id"}));
  EXPECT_EQ(fj["code"], "FAULT_TOOL");
  EXPECT_EQ(fj["severity"], "SEVERITY_CRITICAL");
  EXPECT_EQ(fj["joint_index"], -1);
}

TEST(SampleJson, CameraStatusAndFrame) {
  handpick_CameraStatus s{};
  s.state = handpick_CAMERA_NO_DEVICE;
  dds::SetText(s.message, "no device /dev/video2: it does not exist");
  const json sj = ToJson(s);
  EXPECT_EQ(KeysOf(sj),
            (std::set<std::string>{"robot_id", "wire_version", "state", "source", "width", "height",
                                   "frames_per_s", "bitrate_kbps", "viewers", "frames_sent",
                                   "last_frame_age_us", "time_us", "message"}));
  EXPECT_EQ(sj["state"], "CAMERA_NO_DEVICE");
  EXPECT_EQ(sj["message"], "no device /dev/video2: it does not exist");

  std::uint8_t bytes[5] = {0, 0, 0, 1, 0x65};
  handpick_CameraFrame f{};
  f.data._buffer = bytes;
  f.data._length = 5;
  f.keyframe = true;
  dds::SetText(f.format, "h264");
  const json fj = ToJson(f);
  EXPECT_EQ(KeysOf(fj), (std::set<std::string>{"robot_id", "wire_version", "seq", "capture_time_us",
                                               "capture_mono_us", "keyframe", "width", "height",
                                               "format", "bytes"}));
  EXPECT_EQ(fj["bytes"], 5);
  EXPECT_EQ(fj["format"], "h264");
}

TEST(SampleJson, CameraSignalCarriesItsViewerKindAndText) {
  handpick_CameraSignal c{};
  dds::SetText(c.robot_id, "arm1");
  c.viewer_id = 0xfeedbeefcafe;
  c.from_camera = true;
  c.kind = handpick_SIGNAL_ICE;
  c.mline_index = 1;
  dds::SetText(c.text, "candidate:1 1 UDP 2015363327 127.0.0.1 50000 typ host");
  const json cj = ToJson(c);
  EXPECT_EQ(KeysOf(cj),
            (std::set<std::string>{"robot_id", "viewer_id", "wire_version", "seq", "from_camera",
                                   "kind", "mline_index", "time_us", "text"}));
  EXPECT_EQ(cj["kind"], "SIGNAL_ICE");
  EXPECT_EQ(cj["viewer_id"], 0xfeedbeefcafeu);
  EXPECT_EQ(cj["mline_index"], 1);
  EXPECT_EQ(cj["text"], "candidate:1 1 UDP 2015363327 127.0.0.1 50000 typ host");
}

TEST(SampleJson, UnknownEnumValuesAreNamedUnknown) {
  handpick_Fault f{};
  const std::int32_t newer_code = 99;  // as a newer peer's bytes land in the field
  std::memcpy(&f.code, &newer_code, sizeof newer_code);
  EXPECT_EQ(ToJson(f)["code"], "UNKNOWN");
}

TEST(SampleJson, AnUnterminatedFullTextFieldIsReadToItsEnd) {
  handpick_Fault f{};
  std::memset(f.robot_id, 'r', sizeof(f.robot_id));  // no terminator from the peer
  EXPECT_EQ(ToJson(f)["robot_id"], std::string(sizeof(f.robot_id), 'r'));
}

TEST(SampleJson, InvalidUtf8FromAPeerIsReplacedNotThrown) {
  handpick_Fault f{};
  dds::SetText(f.text, "bad \xff byte");
  const std::string line = ToJsonLine(ToJson(f));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("bad \xef\xbf\xbd byte"), std::string::npos) << line;
  EXPECT_TRUE(json::accept(line)) << line;
}

}  // namespace
}  // namespace handpick::wire
