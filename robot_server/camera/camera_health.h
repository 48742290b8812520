// What the camera is doing, from the frames it delivers and the pipeline's fate: the state,
// frame rate and bitrate over the last second, the last frame's age, and a message saying
// what to do. A stall is a streaming camera whose newest frame is older than the stall limit.
// Thread-safe (frames arrive on GStreamer's thread, the status is read on the node's); no I/O.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <string>

#include "handpick_robot.h"

namespace handpick::camera {

class CameraHealth {
 public:
  // `source` as shown to people ("test pattern", "/dev/video0"); times in microseconds.
  CameraHealth(std::string robot_id, std::string source, std::uint32_t width, std::uint32_t height,
               std::int64_t stall_after_us);

  // One encoded frame of `bytes` left the encoder at `mono_us`.
  void OnFrame(std::int64_t mono_us, std::size_t bytes);
  // The pipeline is being (re)started.
  void OnStarting();
  // The device node is missing, or the pipeline failed: what happened (the message says it).
  void OnNoDevice(const std::string& device, const std::string& why);
  void OnFailed(const std::string& why);
  void OnStopped();
  // Live viewers attached to the stream (the WebRTC branches).
  void SetViewers(std::uint32_t viewers);

  // The status at `now_mono_us` (stamped with `wall_us`).
  handpick_CameraStatus Status(std::int64_t now_mono_us, std::int64_t wall_us) const;
  // True when streaming and the newest frame is older than the stall limit at `now_mono_us`.
  bool Stalled(std::int64_t now_mono_us) const;

 private:
  struct FrameRecord {
    std::int64_t mono_us = 0;
    std::size_t bytes = 0;
  };
  bool StalledLocked(std::int64_t now_mono_us) const;
  void Rates(std::int64_t now_mono_us, double* frames_per_s, double* kbps) const;

  const std::string robot_id_;
  const std::string source_;
  const std::uint32_t width_;
  const std::uint32_t height_;
  const std::int64_t stall_after_us_;
  mutable std::mutex mutex_;
  handpick_CameraState state_ = handpick_CAMERA_STARTING;
  std::string message_;
  std::uint32_t viewers_ = 0;
  std::uint64_t frames_ = 0;
  std::int64_t last_frame_mono_us_ = -1;
  std::array<FrameRecord, 256> recent_{};  // a ring: the last second at up to 256 fps
  std::size_t recent_next_ = 0;
};

}  // namespace handpick::camera
