#include "shared/wire/proto_mirror.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::wire {

// The mirrors are the protobuf package handpick.telemetry (the schema names recordings carry).
using namespace handpick::telemetry;  // NOLINT(google-build-using-namespace)

namespace {

void Vec3Into(const handpick_Vec3& in, Vec3* out) {
  out->set_x(in.x);
  out->set_y(in.y);
  out->set_z(in.z);
}

handpick_Vec3 Vec3From(const Vec3& in) { return handpick_Vec3{in.x(), in.y(), in.z()}; }

void ServoInto(const handpick_ServoState& in, ServoState* out) {
  out->set_position_rad(in.position_rad);
  out->set_velocity_rad_s(in.velocity_rad_s);
  out->set_load_fraction(in.load_fraction);
  out->set_temperature_c(in.temperature_c);
  out->set_voltage_v(in.voltage_v);
  out->set_goal_rad(in.goal_rad);
  out->set_error_flags(in.error_flags);
  out->set_stale(in.stale);
}

handpick_ServoState ServoFrom(const ServoState& in) {
  handpick_ServoState out{};
  out.position_rad = in.position_rad();
  out.velocity_rad_s = in.velocity_rad_s();
  out.load_fraction = in.load_fraction();
  out.temperature_c = in.temperature_c();
  out.voltage_v = in.voltage_v();
  out.goal_rad = in.goal_rad();
  out.error_flags = in.error_flags();
  out.stale = in.stale();
  return out;
}

// Zeroes a wire sample so fields absent from the message read as 0 / "".
template <class T>
void Zero(T* out) {
  std::memset(out, 0, sizeof(T));
}

}  // namespace

void SetDataView(std::string_view bytes, handpick_CameraFrame* out) {
  out->data._buffer = reinterpret_cast<std::uint8_t*>(const_cast<char*>(bytes.data()));
  out->data._length = static_cast<std::uint32_t>(
      std::min<std::size_t>(bytes.size(), handpick_CAMERA_FRAME_BYTES_MAX));
  out->data._maximum = out->data._length;
  out->data._release = false;
}

void ToProtoInto(const handpick_TargetPose& in, TargetPose* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_session_id(in.session_id);
  out->set_seq(in.seq);
  out->set_source_time_us(in.source_time_us);
  out->set_capture_time_us(in.capture_time_us);
  out->set_send_time_us(in.send_time_us);
  Vec3Into(in.position_m, out->mutable_position_m());
  out->set_approach_pitch_rad(in.approach_pitch_rad);
  out->set_wrist_twist_rad(in.wrist_twist_rad);
  out->set_hand_present(in.hand_present);
  out->set_clamped(in.clamped);
  out->set_hand_frame_id(in.hand_frame_id);
  out->set_capture_mono_us(in.capture_mono_us);
  out->set_send_mono_us(in.send_mono_us);
  out->set_echo_robot_mono_us(in.echo_robot_mono_us);
  out->set_echo_receive_mono_us(in.echo_receive_mono_us);
}

void ToProtoInto(const handpick_GestureEvent& in, GestureEvent* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->mutable_station_id()->assign(dds::TextOf(in.station_id));
  out->mutable_operator_name()->assign(dds::TextOf(in.operator_name));
  out->set_session_id(in.session_id);
  out->set_seq(in.seq);
  out->set_kind(static_cast<GestureKind>(in.kind));
  out->set_time_us(in.time_us);
  Vec3Into(in.position_m, out->mutable_position_m());
}

void ToProtoInto(const handpick_OperatorCommand& in, OperatorCommand* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->mutable_station_id()->assign(dds::TextOf(in.station_id));
  out->mutable_operator_name()->assign(dds::TextOf(in.operator_name));
  out->set_session_id(in.session_id);
  out->set_seq(in.seq);
  out->set_kind(static_cast<CommandKind>(in.kind));
  out->set_speed_fraction(in.speed_fraction);
  out->set_harvest_gesture(static_cast<GestureKind>(in.harvest_gesture));
  out->set_time_us(in.time_us);
}

void ToProtoInto(const handpick_HandFrameSample& in, HandFrameSample* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_frame_id(in.frame_id);
  out->set_source_time_us(in.source_time_us);
  out->set_hand_present(in.hand_present);
  Vec3Into(in.palm_position_mm, out->mutable_palm_position_mm());
  Vec3Into(in.palm_normal, out->mutable_palm_normal());
  for (const handpick_Vec3& tip : in.fingertips_mm) Vec3Into(tip, out->add_fingertips_mm());
  out->set_grab_strength(in.grab_strength);
  out->set_pinch_strength(in.pinch_strength);
  out->set_gesture(static_cast<GestureKind>(in.gesture));
}

void ToProtoInto(const handpick_JointState& in, JointState* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_seq(in.seq);
  out->set_time_us(in.time_us);
  for (const handpick_ServoState& joint : in.joints) ServoInto(joint, out->add_joints());
  for (const handpick_ServoState& tool : in.tools) ServoInto(tool, out->add_tools());
  out->set_cutter_on(in.cutter_on);
  out->set_applied_target_seq(in.applied_target_seq);
  out->set_applied_target_capture_time_us(in.applied_target_capture_time_us);
  out->set_goal_write_time_us(in.goal_write_time_us);
  out->set_mono_us(in.mono_us);
  out->set_echo_station_mono_us(in.echo_station_mono_us);
  out->set_echo_receive_mono_us(in.echo_receive_mono_us);
  out->set_applied_target_capture_mono_us(in.applied_target_capture_mono_us);
  out->set_goal_write_mono_us(in.goal_write_mono_us);
  out->set_applied_target_latency_us(in.applied_target_latency_us);
  out->set_latency_uncertainty_us(in.latency_uncertainty_us);
}

void ToProtoInto(const handpick_RobotStatus& in, RobotStatus* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_seq(in.seq);
  out->set_time_us(in.time_us);
  out->set_mode(static_cast<RobotMode>(in.mode));
  out->set_harvest_phase(static_cast<HarvestPhase>(in.harvest_phase));
  out->set_last_fault(static_cast<FaultCode>(in.last_fault));
  out->set_fault_latched(in.fault_latched);
  out->set_rearm_required(in.rearm_required);
  out->set_fruit_count(in.fruit_count);
  out->set_picks_aborted(in.picks_aborted);
  out->set_targets_rejected(in.targets_rejected);
  out->set_last_pick_duration_us(in.last_pick_duration_us);
  out->set_last_pick_time_us(in.last_pick_time_us);
  out->set_operator_link(static_cast<LinkState>(in.operator_link));
  out->set_estop_latched(in.estop_latched);
  out->set_tracking_on(in.tracking_on);
  out->set_arm_moving(in.arm_moving);
  out->set_speed_fraction(in.speed_fraction);
  out->set_harvest_gesture(static_cast<GestureKind>(in.harvest_gesture));
  const std::uint32_t items =
      std::min<std::uint32_t>(in.self_check_count, handpick_SELF_CHECK_ITEMS_MAX);
  for (std::uint32_t i = 0; i < items; ++i) {
    SelfCheckItem* item = out->add_self_check();
    item->mutable_name()->assign(dds::TextOf(in.self_check[i].name));
    item->set_result(static_cast<SelfCheckResult>(in.self_check[i].result));
    item->mutable_detail()->assign(dds::TextOf(in.self_check[i].detail));
  }
  out->set_last_command_seq(in.last_command_seq);
  out->set_last_command_session_id(in.last_command_session_id);
  out->set_servo_timeouts(in.servo_timeouts);
  out->set_servo_corrupt_replies(in.servo_corrupt_replies);
  out->set_servo_error_replies(in.servo_error_replies);
  out->set_targets_late(in.targets_late);
}

void ToProtoInto(const handpick_HarvestEvent& in, HarvestEvent* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_pick_number(in.pick_number);
  out->set_phase(static_cast<HarvestPhase>(in.phase));
  out->set_outcome(static_cast<HarvestOutcome>(in.outcome));
  out->set_duration_us(in.duration_us);
  out->set_time_us(in.time_us);
  out->mutable_reason()->assign(dds::TextOf(in.reason));
  out->mutable_station_id()->assign(dds::TextOf(in.station_id));
  out->mutable_operator_name()->assign(dds::TextOf(in.operator_name));
  out->set_session_id(in.session_id);
}

void ToProtoInto(const handpick_Fault& in, Fault* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_seq(in.seq);
  out->set_code(static_cast<FaultCode>(in.code));
  out->set_severity(static_cast<FaultSeverity>(in.severity));
  out->set_active(in.active);
  out->set_joint_index(in.joint_index);
  out->mutable_text()->assign(dds::TextOf(in.text));
  out->set_time_us(in.time_us);
  out->set_session_id(in.session_id);
}

void ToProtoInto(const handpick_CameraStatus& in, CameraStatus* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_state(static_cast<CameraState>(in.state));
  out->mutable_source()->assign(dds::TextOf(in.source));
  out->set_width(in.width);
  out->set_height(in.height);
  out->set_frames_per_s(in.frames_per_s);
  out->set_bitrate_kbps(in.bitrate_kbps);
  out->set_viewers(in.viewers);
  out->set_frames_sent(in.frames_sent);
  out->set_last_frame_age_us(in.last_frame_age_us);
  out->set_time_us(in.time_us);
  out->mutable_message()->assign(dds::TextOf(in.message));
}

void ToProtoInto(const handpick_CameraFrame& in, CameraFrame* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_wire_version(in.wire_version);
  out->set_seq(in.seq);
  out->set_capture_time_us(in.capture_time_us);
  out->set_capture_mono_us(in.capture_mono_us);
  out->set_keyframe(in.keyframe);
  out->set_width(in.width);
  out->set_height(in.height);
  out->mutable_format()->assign(dds::TextOf(in.format));
  out->mutable_data()->assign(reinterpret_cast<const char*>(in.data._buffer), in.data._length);
}

void ToProtoInto(const handpick_CameraSignal& in, CameraSignal* out) {
  out->Clear();
  out->mutable_robot_id()->assign(dds::TextOf(in.robot_id));
  out->set_viewer_id(in.viewer_id);
  out->set_wire_version(in.wire_version);
  out->set_seq(in.seq);
  out->set_from_camera(in.from_camera);
  out->set_kind(static_cast<CameraSignalKind>(in.kind));
  out->set_mline_index(in.mline_index);
  out->set_time_us(in.time_us);
  out->mutable_text()->assign(dds::TextOf(in.text));
}

#define HANDPICK_TO_PROTO_VALUE(id, c_type, dds_name, role, mirror) \
  mirror ToProto(const c_type& in) {                                \
    mirror out;                                                     \
    ToProtoInto(in, &out);                                          \
    return out;                                                     \
  }
HANDPICK_WIRE_TOPICS(HANDPICK_TO_PROTO_VALUE)
#undef HANDPICK_TO_PROTO_VALUE

void FromProto(const TargetPose& in, handpick_TargetPose* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->session_id = in.session_id();
  out->seq = in.seq();
  out->source_time_us = in.source_time_us();
  out->capture_time_us = in.capture_time_us();
  out->send_time_us = in.send_time_us();
  out->position_m = Vec3From(in.position_m());
  out->approach_pitch_rad = in.approach_pitch_rad();
  out->wrist_twist_rad = in.wrist_twist_rad();
  out->hand_present = in.hand_present();
  out->clamped = in.clamped();
  out->hand_frame_id = in.hand_frame_id();
  out->capture_mono_us = in.capture_mono_us();
  out->send_mono_us = in.send_mono_us();
  out->echo_robot_mono_us = in.echo_robot_mono_us();
  out->echo_receive_mono_us = in.echo_receive_mono_us();
}

void FromProto(const GestureEvent& in, handpick_GestureEvent* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  dds::SetText(out->station_id, in.station_id());
  dds::SetText(out->operator_name, in.operator_name());
  out->session_id = in.session_id();
  out->seq = in.seq();
  out->kind = static_cast<handpick_GestureKind>(in.kind());
  out->time_us = in.time_us();
  out->position_m = Vec3From(in.position_m());
}

void FromProto(const OperatorCommand& in, handpick_OperatorCommand* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  dds::SetText(out->station_id, in.station_id());
  dds::SetText(out->operator_name, in.operator_name());
  out->session_id = in.session_id();
  out->seq = in.seq();
  out->kind = static_cast<handpick_CommandKind>(in.kind());
  out->speed_fraction = in.speed_fraction();
  out->harvest_gesture = static_cast<handpick_GestureKind>(in.harvest_gesture());
  out->time_us = in.time_us();
}

void FromProto(const HandFrameSample& in, handpick_HandFrameSample* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->frame_id = in.frame_id();
  out->source_time_us = in.source_time_us();
  out->hand_present = in.hand_present();
  out->palm_position_mm = Vec3From(in.palm_position_mm());
  out->palm_normal = Vec3From(in.palm_normal());
  const int tips = std::min<int>(in.fingertips_mm_size(), handpick_FINGER_COUNT);
  for (int i = 0; i < tips; ++i) out->fingertips_mm[i] = Vec3From(in.fingertips_mm(i));
  out->grab_strength = in.grab_strength();
  out->pinch_strength = in.pinch_strength();
  out->gesture = static_cast<handpick_GestureKind>(in.gesture());
}

void FromProto(const JointState& in, handpick_JointState* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->seq = in.seq();
  out->time_us = in.time_us();
  const int joints = std::min<int>(in.joints_size(), handpick_JOINT_COUNT);
  for (int i = 0; i < joints; ++i) out->joints[i] = ServoFrom(in.joints(i));
  const int tools = std::min<int>(in.tools_size(), handpick_TOOL_COUNT);
  for (int i = 0; i < tools; ++i) out->tools[i] = ServoFrom(in.tools(i));
  out->cutter_on = in.cutter_on();
  out->applied_target_seq = in.applied_target_seq();
  out->applied_target_capture_time_us = in.applied_target_capture_time_us();
  out->goal_write_time_us = in.goal_write_time_us();
  out->mono_us = in.mono_us();
  out->echo_station_mono_us = in.echo_station_mono_us();
  out->echo_receive_mono_us = in.echo_receive_mono_us();
  out->applied_target_capture_mono_us = in.applied_target_capture_mono_us();
  out->goal_write_mono_us = in.goal_write_mono_us();
  out->applied_target_latency_us = in.applied_target_latency_us();
  out->latency_uncertainty_us = in.latency_uncertainty_us();
}

void FromProto(const RobotStatus& in, handpick_RobotStatus* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->seq = in.seq();
  out->time_us = in.time_us();
  out->mode = static_cast<handpick_RobotMode>(in.mode());
  out->harvest_phase = static_cast<handpick_HarvestPhase>(in.harvest_phase());
  out->last_fault = static_cast<handpick_FaultCode>(in.last_fault());
  out->fault_latched = in.fault_latched();
  out->rearm_required = in.rearm_required();
  out->fruit_count = in.fruit_count();
  out->picks_aborted = in.picks_aborted();
  out->targets_rejected = in.targets_rejected();
  out->last_pick_duration_us = in.last_pick_duration_us();
  out->last_pick_time_us = in.last_pick_time_us();
  out->operator_link = static_cast<handpick_LinkState>(in.operator_link());
  out->estop_latched = in.estop_latched();
  out->tracking_on = in.tracking_on();
  out->arm_moving = in.arm_moving();
  out->speed_fraction = in.speed_fraction();
  out->harvest_gesture = static_cast<handpick_GestureKind>(in.harvest_gesture());
  const int items = std::min<int>(in.self_check_size(), handpick_SELF_CHECK_ITEMS_MAX);
  for (int i = 0; i < items; ++i) {
    dds::SetText(out->self_check[i].name, in.self_check(i).name());
    out->self_check[i].result = static_cast<handpick_SelfCheckResult>(in.self_check(i).result());
    dds::SetText(out->self_check[i].detail, in.self_check(i).detail());
  }
  out->self_check_count = static_cast<std::uint32_t>(items);
  out->last_command_seq = in.last_command_seq();
  out->last_command_session_id = in.last_command_session_id();
  out->servo_timeouts = in.servo_timeouts();
  out->servo_corrupt_replies = in.servo_corrupt_replies();
  out->servo_error_replies = in.servo_error_replies();
  out->targets_late = in.targets_late();
}

void FromProto(const HarvestEvent& in, handpick_HarvestEvent* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->pick_number = in.pick_number();
  out->phase = static_cast<handpick_HarvestPhase>(in.phase());
  out->outcome = static_cast<handpick_HarvestOutcome>(in.outcome());
  out->duration_us = in.duration_us();
  out->time_us = in.time_us();
  dds::SetText(out->reason, in.reason());
  dds::SetText(out->station_id, in.station_id());
  dds::SetText(out->operator_name, in.operator_name());
  out->session_id = in.session_id();
}

void FromProto(const Fault& in, handpick_Fault* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->seq = in.seq();
  out->code = static_cast<handpick_FaultCode>(in.code());
  out->severity = static_cast<handpick_FaultSeverity>(in.severity());
  out->active = in.active();
  out->joint_index = static_cast<std::int16_t>(in.joint_index());
  dds::SetText(out->text, in.text());
  out->time_us = in.time_us();
  out->session_id = in.session_id();
}

void FromProto(const CameraStatus& in, handpick_CameraStatus* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->state = static_cast<handpick_CameraState>(in.state());
  dds::SetText(out->source, in.source());
  out->width = in.width();
  out->height = in.height();
  out->frames_per_s = in.frames_per_s();
  out->bitrate_kbps = in.bitrate_kbps();
  out->viewers = in.viewers();
  out->frames_sent = in.frames_sent();
  out->last_frame_age_us = in.last_frame_age_us();
  out->time_us = in.time_us();
  dds::SetText(out->message, in.message());
}

void FromProto(const CameraFrame& in, handpick_CameraFrame* out) {
  Zero(out);
  SetDataView(in.data(), out);
  dds::SetText(out->robot_id, in.robot_id());
  out->wire_version = in.wire_version();
  out->seq = in.seq();
  out->capture_time_us = in.capture_time_us();
  out->capture_mono_us = in.capture_mono_us();
  out->keyframe = in.keyframe();
  out->width = in.width();
  out->height = in.height();
  dds::SetText(out->format, in.format());
}

void FromProto(const CameraSignal& in, handpick_CameraSignal* out) {
  Zero(out);
  dds::SetText(out->robot_id, in.robot_id());
  out->viewer_id = in.viewer_id();
  out->wire_version = in.wire_version();
  out->seq = in.seq();
  out->from_camera = in.from_camera();
  out->kind = static_cast<handpick_CameraSignalKind>(in.kind());
  out->mline_index = static_cast<std::uint16_t>(in.mline_index());
  out->time_us = in.time_us();
  dds::SetText(out->text, in.text());
}

}  // namespace handpick::wire
