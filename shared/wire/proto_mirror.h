// Conversions between the DDS wire types (idl/*.idl, C structs) and their protobuf mirrors
// (proto/handpick/telemetry/*.proto, package handpick.telemetry: the schema names recordings
// carry, so they stay when code moves). The *Into forms reuse the target's allocations, so a
// tap converting every sample into one message object allocates only while it warms up.
#pragma once

#include <string_view>

#include "handpick/telemetry/camera_signal.pb.h"
#include "handpick/telemetry/operator.pb.h"
#include "handpick/telemetry/robot.pb.h"
#include "handpick_camera_signal.h"
#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/wire/wire_topics.h"

namespace handpick::wire {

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
#define HANDPICK_PROTO_MIRROR_CONVERSIONS(id, c_type, dds_name, role, mirror) \
  template <>                                                                 \
  struct ProtoMirror<c_type> {                                                \
    using type = telemetry::mirror;                                           \
  };                                                                          \
  void ToProtoInto(const c_type& in, telemetry::mirror* out);                 \
  telemetry::mirror ToProto(const c_type& in);                                \
  void FromProto(const telemetry::mirror& in, c_type* out);
HANDPICK_WIRE_TOPICS(HANDPICK_PROTO_MIRROR_CONVERSIONS)
#undef HANDPICK_PROTO_MIRROR_CONVERSIONS

// A camera frame's data as a view of `bytes` (at most the wire's bound), not a copy: valid
// while they live unchanged, and never freed by DDS.
void SetDataView(std::string_view bytes, handpick_CameraFrame* out);

}  // namespace handpick::wire
