// The camera's GStreamer pipeline: source → I420 → frame stamp → H.264 → tee → DDS appsink.
//
//   videotestsrc | v4l2src [! jpegdec] ! valve ! videoconvert ! video/x-raw,format=I420
//     ! x264enc name=encoder (stamp probe on its sink pad: frame_stamp.h)
//     ! h264parse ! video/x-h264,stream-format=byte-stream,alignment=au
//     ! tee name=h264 ! queue name=dds_queue ! appsink name=dds_sink
//
// Other consumers (the WebRTC viewers) attach their own branch to the tee: request a src pad
// from tee(), link a queue to it, then sync the new elements' states with the pipeline's.
// Each branch gets the same Annex-B access units, one per buffer, key frames every
// keyframe_interval frames, no B-frames, constrained-baseline profile, SPS/PPS before every
// key frame (so a branch joining late starts at the next key frame).
//
// I/O (a camera device, GStreamer threads); not for the control process: the camera runs as
// its own program (robot_server/camera/main.cc) so a media fault cannot stall the arm.
#pragma once

#include <gst/app/gstappsink.h>
#include <gst/gst.h>

#include <array>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>

#include "handpick/config/camera.pb.h"
#include "robot_server/camera/frame_stamp.h"

namespace handpick::camera {

// One encoded access unit as it leaves the encoder.
struct EncodedFrame {
  std::span<const std::uint8_t> annex_b;  // H.264 Annex-B access unit (start codes, SPS/PPS)
  bool keyframe = false;                  // an IDR picture: decoding can start here
  FrameStamp stamp;                       // counter and capture time drawn into its pixels
  std::int64_t capture_mono_us = 0;       // CLOCK_MONOTONIC at capture, microseconds
};

class CameraPipeline {
 public:
  // Called on the pipeline's streaming thread for each access unit; must not block long.
  using FrameCallback = std::function<void(const EncodedFrame&)>;

  // Builds (does not start) the pipeline of `config`. Throws std::runtime_error when
  // GStreamer lacks an element (a missing plugin package: the message names it).
  CameraPipeline(const config::CameraConfig& config, FrameCallback on_frame);
  ~CameraPipeline();
  CameraPipeline(const CameraPipeline&) = delete;
  CameraPipeline& operator=(const CameraPipeline&) = delete;

  // The gst-launch description of `config`'s pipeline (logged at start, useful by hand).
  static std::string Describe(const config::CameraConfig& config);

  // Sets the pipeline playing and waits up to `timeout_ms` for it to get there. Returns the
  // error that stopped it ("Cannot identify device '/dev/video3'." ...) or nullopt.
  std::optional<std::string> Start(int timeout_ms);
  // Stops the pipeline (state NULL); the frame callback is not called after it returns.
  void Stop();
  // Fault injection (tests, demos): true drops every raw frame after the source, so the
  // pipeline stays up but delivers nothing, like a camera whose driver hung.
  void SetSourceBlocked(bool blocked);
  // The encoder's target bitrate, kbit/s, changed while it runs (congestion control).
  void SetBitrate(int kbps);
  // The first error or end-of-stream posted since the last call (a camera unplugged while
  // streaming), or nullopt. Never blocks.
  std::optional<std::string> TakeError();

  // For attaching viewer branches (see the header comment). Owned by this object.
  GstPipeline* pipeline() const { return GST_PIPELINE(pipeline_); }
  GstElement* tee() const { return tee_; }

 private:
  // Where the stamp of each frame waits between the encoder's input and its output, found
  // again by the capture time (microseconds) the frame carries as a reference-timestamp meta.
  struct PendingStamp {
    GstClockTime capture_us = GST_CLOCK_TIME_NONE;
    FrameStamp stamp;
    std::int64_t capture_mono_us = 0;
  };

  static GstPadProbeReturn OnRawFrame(GstPad* pad, GstPadProbeInfo* info, gpointer self);
  static GstFlowReturn OnEncodedSample(GstAppSink* sink, gpointer self);
  void StampRawFrame(GstPad* pad, GstPadProbeInfo* info);
  void DeliverEncoded(GstBuffer* buffer);
  PendingStamp TakePendingStamp(GstClockTime capture_us);

  GstElement* pipeline_ = nullptr;
  GstElement* tee_ = nullptr;
  FrameCallback on_frame_;
  std::uint32_t next_counter_ = 0;  // streaming thread only
  std::mutex pending_mutex_;
  std::array<PendingStamp, 64> pending_{};
  std::size_t pending_next_ = 0;
};

}  // namespace handpick::camera
