// Translation from the station's own types (hand frames, pipeline targets, commands) to the
// IDL samples it publishes. Pure and allocation-free: the hand thread calls them every frame.
// Clock stamps are left to the caller, which takes them as close to the write as it can.
#pragma once

#include <cstdint>
#include <string_view>

#include "handpick_operator.h"
#include "shared/hand/gesture_event.h"
#include "shared/hand/hand_frame.h"
#include "shared/hand/hand_pipeline.h"

namespace handpick::station {

// Every command, gesture and target of a station session names its robot, station and session.
struct StationIdentity {
  std::string_view robot_id;
  std::string_view station_id;
  std::uint64_t session_id = 0;
  std::string_view operator_name;  // empty when not configured
};

// A target numbered `seq` without a hand: the heartbeat, and the base of a hand's target.
handpick_TargetPose MakeTargetPose(const StationIdentity& who, std::uint64_t seq,
                                   std::int64_t source_time_us);
// Adds the frame's ids and, when the pipeline mapped a hand, its target.
void FillHandTarget(const hand::HandFrame& frame, const hand::HandPipelineOutput& output,
                    handpick_TargetPose* pose);

// The hand as monitors and recorders see it.
handpick_HandFrameSample MakeHandFrameSample(std::string_view robot_id,
                                             const hand::HandFrame& frame);

// The wire kind of a detected gesture; GESTURE_NONE for those the robot never hears of.
handpick_GestureKind GestureToSend(hand::GestureType type);
handpick_GestureEvent MakeGesture(const StationIdentity& who, std::uint64_t seq,
                                  handpick_GestureKind kind, std::int64_t time_us);

// `value` is the speed fraction of SET_SPEED and the gesture of SET_HARVEST_GESTURE
// (above 0.5 pinch, else double tap); time_us is stamped when written.
handpick_OperatorCommand MakeCommand(const StationIdentity& who, std::uint64_t seq,
                                     handpick_CommandKind kind, double value);

}  // namespace handpick::station
