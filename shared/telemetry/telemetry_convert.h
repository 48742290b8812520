// Conversions between the DDS wire types (idl/*.idl, C structs) and their protobuf mirrors
// (proto/handpick/telemetry/*.proto). The *Into forms reuse the target's allocations, so a
// tap converting every sample into one message object allocates only while it warms up.
#pragma once

#include "foxglove/CompressedVideo.pb.h"
#include "foxglove/Log.pb.h"
#include "handpick/telemetry/camera_signal.pb.h"
#include "handpick/telemetry/operator.pb.h"
#include "handpick/telemetry/robot.pb.h"
#include "handpick_camera_signal.h"
#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/wire/wire_topics.h"

namespace handpick::telemetry {

// The protobuf mirror of each wire type: ProtoMirrorOf<handpick_JointState> is JointState.
template <class WireSample>
struct ProtoMirror;
template <class WireSample>
using ProtoMirrorOf = typename ProtoMirror<WireSample>::type;

// For every row of the topic table (shared/wire/wire_topics.h), with `mirror` its message:
//   void ToProtoInto(const c_type& in, mirror* out);  DDS -> protobuf into an existing message
//                                                     (cleared first)
//   mirror ToProto(const c_type& in);                 DDS -> protobuf as a new message
//   void FromProto(const mirror& in, c_type* out);    protobuf -> DDS (replay): strings longer
//                                                     than the wire bound are truncated, missing
//                                                     array entries are zero, `out` is
//                                                     overwritten entirely; a CameraFrame's
//                                                     data is a view of `in`'s bytes (valid
//                                                     while `in` lives unchanged)
#define HANDPICK_TELEMETRY_CONVERSIONS(id, c_type, dds_name, role, mirror) \
  template <>                                                              \
  struct ProtoMirror<c_type> {                                             \
    using type = mirror;                                                   \
  };                                                                       \
  void ToProtoInto(const c_type& in, mirror* out);                         \
  mirror ToProto(const c_type& in);                                        \
  void FromProto(const mirror& in, c_type* out);
HANDPICK_WIRE_TOPICS(HANDPICK_TELEMETRY_CONVERSIONS)
#undef HANDPICK_TELEMETRY_CONVERSIONS

// A fault as a Foxglove log line: level from the severity (CRITICAL -> FATAL), message
// "FAULT_SERVO_TIMEOUT raised (joint 2): <text>" or "... cleared", name "robot_server/<robot>".
void FaultLogInto(const handpick_Fault& fault, foxglove::Log* out);

// A camera frame as Foxglove video: timestamp = capture time, frame "<frame_prefix>camera",
// the Annex-B bytes, format as on the wire ("h264").
void CompressedVideoInto(const handpick_CameraFrame& frame, std::string_view frame_prefix,
                         foxglove::CompressedVideo* out);
// The inverse for replay: robot id from frame_id "<robot>/camera", key frame when the data
// holds an IDR slice, `seq` as given, width and height 0 (not recorded). The data is a view of
// `in`'s bytes (valid while `in` lives unchanged).
void CameraFrameFromVideo(const foxglove::CompressedVideo& in, std::uint64_t seq,
                          handpick_CameraFrame* out);
// True when the H.264 Annex-B access unit holds an IDR slice (NAL unit type 5).
bool ContainsH264Idr(std::string_view annex_b);

}  // namespace handpick::telemetry
