#include "operator_station/station/station_wire.h"

#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"

namespace handpick::station {
namespace {

handpick_Vec3 ToWire(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

handpick_TargetPose MakeTargetPose(const StationIdentity& who, std::uint64_t seq,
                                   std::int64_t source_time_us) {
  auto pose = dds::MakeSample<handpick_TargetPose>(who.robot_id);
  pose.session_id = who.session_id;
  pose.seq = seq;
  pose.source_time_us = source_time_us;
  pose.hand_present = false;
  return pose;
}

void FillHandTarget(const hand::HandFrame& frame, const hand::HandPipelineOutput& output,
                    handpick_TargetPose* pose) {
  pose->hand_frame_id = frame.frame_id;
  pose->hand_present = output.target.has_value();
  if (!output.target) return;
  pose->position_m = ToWire(output.target->position_m);
  pose->clamped = output.target->clamped.any();
}

handpick_HandFrameSample MakeHandFrameSample(std::string_view robot_id,
                                             const hand::HandFrame& frame) {
  auto sample = dds::MakeSample<handpick_HandFrameSample>(robot_id);
  sample.frame_id = frame.frame_id;
  sample.source_time_us = frame.timestamp_us;
  sample.hand_present = frame.hand.has_value();
  if (!frame.hand) return sample;
  const hand::HandState& h = *frame.hand;
  sample.palm_position_mm = ToWire(h.palm_position_mm);
  sample.palm_normal = ToWire(h.palm_normal);
  for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
    sample.fingertips_mm[f] = ToWire(h.fingers[f].tip_position_mm);
  }
  sample.grab_strength = h.grab_strength;
  sample.pinch_strength = h.pinch_strength;
  return sample;
}

handpick_GestureKind GestureToSend(hand::GestureType type) {
  switch (type) {
    case hand::GestureType::kHarvestTrigger:
      return handpick_GESTURE_HARVEST;
    case hand::GestureType::kDoubleTap:
      return handpick_GESTURE_DOUBLE_TAP;
    case hand::GestureType::kTap:
    case hand::GestureType::kPinch:
      break;
  }
  return handpick_GESTURE_NONE;
}

handpick_GestureEvent MakeGesture(const StationIdentity& who, std::uint64_t seq,
                                  handpick_GestureKind kind, std::int64_t time_us) {
  auto gesture = dds::MakeSample<handpick_GestureEvent>(who.robot_id);
  dds::SetText(gesture.station_id, who.station_id);
  dds::SetText(gesture.operator_name, who.operator_name);
  gesture.session_id = who.session_id;
  gesture.seq = seq;
  gesture.kind = kind;
  gesture.time_us = time_us;
  return gesture;
}

handpick_OperatorCommand MakeCommand(const StationIdentity& who, std::uint64_t seq,
                                     handpick_CommandKind kind, double value) {
  auto command = dds::MakeSample<handpick_OperatorCommand>(who.robot_id);
  dds::SetText(command.station_id, who.station_id);
  dds::SetText(command.operator_name, who.operator_name);
  command.session_id = who.session_id;
  command.seq = seq;
  command.kind = kind;
  command.speed_fraction = value;
  command.harvest_gesture = value > 0.5 ? handpick_GESTURE_PINCH : handpick_GESTURE_DOUBLE_TAP;
  return command;
}

}  // namespace handpick::station
