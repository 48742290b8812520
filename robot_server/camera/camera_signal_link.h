// The camera's end of the WebRTC signalling over DDS (topic handpick_camera_signal, keyed by
// robot id and viewer id): viewers' joins, answers, candidates and leaves into WebRtcViewers,
// and its offers, candidates and drops back out. The console and dashboard relay the other end.
#pragma once

#include <atomic>
#include <string>

#include "handpick_camera_signal.h"
#include "robot_server/camera/webrtc_viewers.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/dds/writer.h"

namespace handpick::camera {

class CameraSignalLink {
 public:
  CameraSignalLink(const dds::Participant& participant, std::string robot_id);

  // Hands every viewer signal that arrived to `viewers`; returns how many were taken.
  std::size_t Poll(WebRtcViewers& viewers);
  // Writes one signal to its viewer (from any thread: WebRtcViewers calls it from GStreamer's).
  void Send(const OutgoingSignal& signal);

 private:
  void Dispatch(const handpick_CameraSignal& signal, WebRtcViewers& viewers);

  std::string robot_id_;
  dds::Reader<handpick_CameraSignal> reader_;
  dds::Writer<handpick_CameraSignal> writer_;
  std::atomic<std::uint64_t> seq_{0};
};

}  // namespace handpick::camera
