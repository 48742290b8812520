// handpick-camera's node: runs the camera pipeline, publishes its encoded frames
// (handpick_camera_frame, best-effort) and its health (handpick_camera_status, a few times a
// second) over DDS, serves the live video to the pages over WebRTC (signalling on
// handpick_camera_signal), and restarts the pipeline when the device is missing, fails or stalls.
// A process of its own: nothing here can hold up the arm's control loop.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "handpick/config/camera.pb.h"
#include "handpick_robot.h"
#include "robot_server/camera/camera_health.h"
#include "robot_server/camera/camera_pipeline.h"
#include "robot_server/camera/camera_signal_link.h"
#include "robot_server/camera/loss_based_bitrate.h"
#include "robot_server/camera/webrtc_viewers.h"
#include "shared/dds/participant.h"
#include "shared/dds/writer.h"
#include "shared/logging/logging.h"

namespace handpick::camera {

struct CameraNodeOptions {
  config::CameraConfig config;
  std::string robot_id = "arm1";
  double run_seconds = 0;  // stop after this long; 0 = until asked to stop
  // Fault injection for tests and demos: the source stops delivering after this many seconds
  // (the pipeline stays up: a stalled camera). 0 = never.
  double stall_after_s = 0;
  // Called each time a pipeline starts streaming (attach viewer branches to its tee here).
  std::function<void(CameraPipeline&)> on_pipeline_started{};
};

class CameraNode {
 public:
  // Creates the DDS writers (start-up; throws dds::DdsError).
  CameraNode(const dds::Participant& participant, CameraNodeOptions options);

  // Runs until `stop` is set or run_seconds pass; returns a handpick exit code.
  int Run(const std::atomic<bool>& stop);

  // The health record (viewer counts go in here).
  CameraHealth& health() { return health_; }

 private:
  // One life of a pipeline: start, stream until it fails, stalls too long or `stop`.
  void RunPipelineOnce(const std::atomic<bool>& stop, std::int64_t end_mono_us);
  bool DeviceMissing();
  // Hands the viewers' signals to this pipeline's branches, drops stale ones, counts them.
  void ServeViewers();
  // Congestion control: every report period, the viewers' newest receiver reports set the
  // shared encoder's bitrate (loss_based_bitrate.h).
  void AdaptBitrate(CameraPipeline& pipeline, SharedEncoderBitrate& bitrate, int* encoder_kbps);
  void OnFrame(const EncodedFrame& frame);
  void PublishStatus();
  // Sleeps up to `ms` in status periods, publishing status; false when asked to stop.
  bool WaitPublishing(std::int64_t ms, const std::atomic<bool>& stop, std::int64_t end_mono_us);

  CameraNodeOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  CameraHealth health_;
  dds::Writer<handpick_CameraStatus> status_writer_;
  // Only watchers (a recorder, Foxglove) read frames: written in the watchers' partition.
  dds::Writer<handpick_CameraFrame> frame_writer_;
  CameraSignalLink signal_link_;
  // The WebRTC branches of the running pipeline; null between pipelines (a restart drops them
  // with a leave, and the pages join the next pipeline).
  std::unique_ptr<WebRtcViewers> viewers_;
  handpick_CameraFrame frame_sample_;  // streaming thread only
  std::uint64_t frames_too_large_ = 0;
  std::int64_t started_mono_us_ = 0;
};

}  // namespace handpick::camera
