#include "shared/wire/sample_json.h"

#include <algorithm>
#include <cstddef>
#include <string>

#include "shared/dds/text_field.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::wire {
namespace {

using nlohmann::json;

template <std::size_t N>
std::string Text(const char (&field)[N]) {
  return std::string(dds::TextOf(field));
}

std::string Name(std::string_view enum_name) { return std::string(enum_name); }

template <class T, std::size_t N>
json ArrayOf(const T (&items)[N], std::size_t count = N) {
  json array = json::array();
  for (std::size_t i = 0; i < std::min(count, N); ++i) array.push_back(ToJson(items[i]));
  return array;
}

}  // namespace

json ToJson(const handpick_Vec3& v) { return {{"x", v.x}, {"y", v.y}, {"z", v.z}}; }

json ToJson(const handpick_ServoState& servo) {
  return {{"position_rad", servo.position_rad},   {"velocity_rad_s", servo.velocity_rad_s},
          {"load_fraction", servo.load_fraction}, {"temperature_c", servo.temperature_c},
          {"voltage_v", servo.voltage_v},         {"goal_rad", servo.goal_rad},
          {"error_flags", servo.error_flags},     {"stale", servo.stale}};
}

json ToJson(const handpick_SelfCheckItem& item) {
  return {{"name", Text(item.name)},
          {"result", Name(wire::SelfCheckResultName(item.result))},
          {"detail", Text(item.detail)}};
}

json ToJson(const handpick_TargetPose& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"session_id", s.session_id},
          {"seq", s.seq},
          {"source_time_us", s.source_time_us},
          {"capture_time_us", s.capture_time_us},
          {"send_time_us", s.send_time_us},
          {"position_m", ToJson(s.position_m)},
          {"approach_pitch_rad", s.approach_pitch_rad},
          {"wrist_twist_rad", s.wrist_twist_rad},
          {"hand_present", s.hand_present},
          {"clamped", s.clamped},
          {"hand_frame_id", s.hand_frame_id},
          {"capture_mono_us", s.capture_mono_us},
          {"send_mono_us", s.send_mono_us},
          {"echo_robot_mono_us", s.echo_robot_mono_us},
          {"echo_receive_mono_us", s.echo_receive_mono_us}};
}

json ToJson(const handpick_GestureEvent& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"station_id", Text(s.station_id)},
          {"operator_name", Text(s.operator_name)},
          {"session_id", s.session_id},
          {"seq", s.seq},
          {"kind", Name(wire::GestureKindName(s.kind))},
          {"time_us", s.time_us},
          {"position_m", ToJson(s.position_m)}};
}

json ToJson(const handpick_OperatorCommand& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"station_id", Text(s.station_id)},
          {"operator_name", Text(s.operator_name)},
          {"session_id", s.session_id},
          {"seq", s.seq},
          {"kind", Name(wire::CommandKindName(s.kind))},
          {"speed_fraction", s.speed_fraction},
          {"harvest_gesture", Name(wire::GestureKindName(s.harvest_gesture))},
          {"time_us", s.time_us}};
}

json ToJson(const handpick_HandFrameSample& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"frame_id", s.frame_id},
          {"source_time_us", s.source_time_us},
          {"hand_present", s.hand_present},
          {"palm_position_mm", ToJson(s.palm_position_mm)},
          {"palm_normal", ToJson(s.palm_normal)},
          {"fingertips_mm", ArrayOf(s.fingertips_mm)},
          {"grab_strength", s.grab_strength},
          {"pinch_strength", s.pinch_strength},
          {"gesture", Name(wire::GestureKindName(s.gesture))}};
}

json ToJson(const handpick_JointState& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"seq", s.seq},
          {"time_us", s.time_us},
          {"joints", ArrayOf(s.joints)},
          {"tools", ArrayOf(s.tools)},
          {"cutter_on", s.cutter_on},
          {"applied_target_seq", s.applied_target_seq},
          {"applied_target_capture_time_us", s.applied_target_capture_time_us},
          {"goal_write_time_us", s.goal_write_time_us},
          {"mono_us", s.mono_us},
          {"echo_station_mono_us", s.echo_station_mono_us},
          {"echo_receive_mono_us", s.echo_receive_mono_us},
          {"applied_target_capture_mono_us", s.applied_target_capture_mono_us},
          {"goal_write_mono_us", s.goal_write_mono_us},
          {"applied_target_latency_us", s.applied_target_latency_us},
          {"latency_uncertainty_us", s.latency_uncertainty_us}};
}

json ToJson(const handpick_RobotStatus& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"seq", s.seq},
          {"time_us", s.time_us},
          {"mode", Name(wire::RobotModeName(s.mode))},
          {"harvest_phase", Name(wire::HarvestPhaseName(s.harvest_phase))},
          {"last_fault", Name(wire::FaultCodeName(s.last_fault))},
          {"fault_latched", s.fault_latched},
          {"rearm_required", s.rearm_required},
          {"fruit_count", s.fruit_count},
          {"picks_aborted", s.picks_aborted},
          {"targets_rejected", s.targets_rejected},
          {"targets_late", s.targets_late},
          {"last_pick_duration_us", s.last_pick_duration_us},
          {"last_pick_time_us", s.last_pick_time_us},
          {"operator_link", Name(wire::LinkStateName(s.operator_link))},
          {"estop_latched", s.estop_latched},
          {"tracking_on", s.tracking_on},
          {"arm_moving", s.arm_moving},
          {"speed_fraction", s.speed_fraction},
          {"harvest_gesture", Name(wire::GestureKindName(s.harvest_gesture))},
          {"self_check", ArrayOf(s.self_check, s.self_check_count)},
          {"self_check_count", s.self_check_count},
          {"last_command_seq", s.last_command_seq},
          {"last_command_session_id", s.last_command_session_id}};
}

json ToJson(const handpick_HarvestEvent& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"pick_number", s.pick_number},
          {"phase", Name(wire::HarvestPhaseName(s.phase))},
          {"outcome", Name(wire::HarvestOutcomeName(s.outcome))},
          {"duration_us", s.duration_us},
          {"time_us", s.time_us},
          {"reason", Text(s.reason)},
          {"station_id", Text(s.station_id)},
          {"operator_name", Text(s.operator_name)},
          {"session_id", s.session_id}};
}

json ToJson(const handpick_Fault& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"seq", s.seq},
          {"code", Name(wire::FaultCodeName(s.code))},
          {"severity", Name(wire::FaultSeverityName(s.severity))},
          {"active", s.active},
          {"joint_index", s.joint_index},
          {"text", Text(s.text)},
          {"time_us", s.time_us},
          {"session_id", s.session_id}};
}

json ToJson(const handpick_CameraStatus& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"state", Name(wire::CameraStateName(s.state))},
          {"source", Text(s.source)},
          {"width", s.width},
          {"height", s.height},
          {"frames_per_s", s.frames_per_s},
          {"bitrate_kbps", s.bitrate_kbps},
          {"viewers", s.viewers},
          {"frames_sent", s.frames_sent},
          {"last_frame_age_us", s.last_frame_age_us},
          {"time_us", s.time_us},
          {"message", Text(s.message)}};
}

json ToJson(const handpick_CameraFrame& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"wire_version", s.wire_version},
          {"seq", s.seq},
          {"capture_time_us", s.capture_time_us},
          {"capture_mono_us", s.capture_mono_us},
          {"keyframe", s.keyframe},
          {"width", s.width},
          {"height", s.height},
          {"format", Text(s.format)},
          {"bytes", s.data._length}};
}

json ToJson(const handpick_CameraSignal& s) {
  return {{"robot_id", Text(s.robot_id)},
          {"viewer_id", s.viewer_id},
          {"wire_version", s.wire_version},
          {"seq", s.seq},
          {"from_camera", s.from_camera},
          {"kind", Name(wire::CameraSignalKindName(s.kind))},
          {"mline_index", s.mline_index},
          {"time_us", s.time_us},
          {"text", Text(s.text)}};
}

std::string ToJsonLine(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace handpick::wire
