// The wire's samples in Foxglove's well-known schemas (proto/foxglove/*.proto): faults as log
// lines, camera frames as compressed video, and the video back into frames for replay.
#pragma once

#include <cstdint>
#include <string_view>

#include "foxglove/CompressedVideo.pb.h"
#include "foxglove/Log.pb.h"
#include "handpick_camera_signal.h"
#include "handpick_robot.h"

namespace handpick::telemetry {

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
