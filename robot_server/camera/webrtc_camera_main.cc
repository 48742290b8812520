// handpick-camera-webrtc: a moving 640x480 test picture, each frame stamped with its counter
// and capture time (the stamp of robot_server/camera's frame_stamp.h: 16-pixel cells, sync
// 1 0, counter 32 bits, capture µs 64 bits, XOR check 8 bits), H.264 with low-latency settings
// (no B-frames, 1 s GOP, zero-latency tuning), served to every viewer over WebRTC with the
// signalling over DDS. A stand-in for the camera process of issue 15 until its pipeline
// carries WebRtcViewers; the browser tests and the glass-to-glass bench run against it.
#include <gst/gst.h>
#include <gst/video/video.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstring>
#include <iostream>
#include <thread>

#include "robot_server/camera/camera_signal_link.h"
#include "robot_server/camera/webrtc_viewers.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/wall_clock.h"
#include "shared/logging/logging.h"

namespace {

using namespace handpick;

std::atomic<bool> g_stop{false};
void OnStopSignal(int) { g_stop.store(true); }

struct PictureOptions {
  int width = 640;
  int height = 480;
  int fps = 30;
  int bitrate_kbps = 1500;
  int keyframe_interval = 30;
};

constexpr int kCellPx = 16;

// Fills one stamp cell of an I420 frame: luma 235 (1) or 16 (0), neutral chroma.
void FillCell(GstVideoFrame& frame, int cell, bool one) {
  const int per_row = GST_VIDEO_FRAME_WIDTH(&frame) / kCellPx;
  const int x0 = (cell % per_row) * kCellPx;
  const int y0 = (cell / per_row) * kCellPx;
  for (int plane = 0; plane < 3; ++plane) {
    const int scale = plane == 0 ? 1 : 2;
    auto* data = static_cast<std::uint8_t*>(GST_VIDEO_FRAME_PLANE_DATA(&frame, plane));
    const int stride = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, plane);
    const std::uint8_t value = plane == 0 ? (one ? 235 : 16) : 128;
    for (int y = y0 / scale; y < (y0 + kCellPx) / scale; ++y)
      std::memset(data + y * stride + x0 / scale, value, kCellPx / scale);
  }
}

// Draws counter and capture time into the frame's top rows (most significant bit first).
void DrawStamp(GstVideoFrame& frame, std::uint32_t counter, std::int64_t capture_us) {
  std::uint8_t bytes[12];
  for (int i = 0; i < 4; ++i) bytes[i] = static_cast<std::uint8_t>(counter >> (24 - 8 * i));
  for (int i = 0; i < 8; ++i)
    bytes[4 + i] =
        static_cast<std::uint8_t>(static_cast<std::uint64_t>(capture_us) >> (56 - 8 * i));
  std::uint8_t check = 0;
  for (const std::uint8_t b : bytes) check ^= b;
  int cell = 0;
  FillCell(frame, cell++, true);
  FillCell(frame, cell++, false);
  auto put = [&](std::uint64_t value, int bits) {
    for (int bit = bits - 1; bit >= 0; --bit) FillCell(frame, cell++, (value >> bit) & 1);
  };
  put(counter, 32);
  put(static_cast<std::uint64_t>(capture_us), 64);
  put(check, 8);
}

// Stamps each raw frame on its way into the encoder (capture time = now, the source is live).
GstPadProbeReturn StampFrame(GstPad* pad, GstPadProbeInfo* info, gpointer data) {
  auto* counter = static_cast<std::uint32_t*>(data);
  GstBuffer* buffer = gst_buffer_make_writable(gst_pad_probe_info_get_buffer(info));
  GST_PAD_PROBE_INFO_DATA(info) = buffer;
  GstVideoInfo video;
  GstCaps* caps = gst_pad_get_current_caps(pad);
  if (caps && gst_video_info_from_caps(&video, caps)) {
    GstVideoFrame frame;
    if (gst_video_frame_map(&frame, &video, buffer, GST_MAP_WRITE)) {
      DrawStamp(frame, (*counter)++, dds::WallClockMicros());
      gst_video_frame_unmap(&frame);
    }
  }
  if (caps) gst_caps_unref(caps);
  return GST_PAD_PROBE_OK;
}

std::string PipelineText(const PictureOptions& o) {
  return "videotestsrc is-live=true pattern=ball ! video/x-raw,format=I420,width=" +
         std::to_string(o.width) + ",height=" + std::to_string(o.height) +
         ",framerate=" + std::to_string(o.fps) +
         "/1 ! x264enc name=encoder tune=zerolatency speed-preset=ultrafast bframes=0 "
         "key-int-max=" +
         std::to_string(o.keyframe_interval) + " bitrate=" + std::to_string(o.bitrate_kbps) +
         " ! video/x-h264,profile=constrained-baseline ! h264parse ! tee name=h264 "
         "allow-not-linked=true";
}

camera::WebRtcViewerOptions ViewerOptions(const config::WebRtcConfig& config) {
  camera::WebRtcViewerOptions options;
  options.stun_url = config.stun_url();
  if (config.has_turn()) {
    options.turn_url = config.turn().url();
    options.turn_username = config.turn().username();
    options.turn_credential = config.turn().credential();
  }
  options.max_viewers = static_cast<std::size_t>(config.max_viewers());
  options.connect_timeout = std::chrono::milliseconds(config.connect_timeout_ms());
  return options;
}

// The first error on the bus, or "".
std::string BusError(GstElement* pipeline) {
  GstBus* bus = gst_element_get_bus(pipeline);
  std::string error;
  while (GstMessage* message = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR)) {
    GError* e = nullptr;
    gst_message_parse_error(message, &e, nullptr);
    if (error.empty()) error = std::string(GST_OBJECT_NAME(message->src)) + ": " + e->message;
    g_error_free(e);
    gst_message_unref(message);
  }
  gst_object_unref(bus);
  return error;
}

int Serve(const dds::DdsFlags& dds_flags, const config::WebRtcConfig& config,
          const PictureOptions& picture) {
  GError* error = nullptr;
  GstElement* pipeline = gst_parse_launch(PipelineText(picture).c_str(), &error);
  if (pipeline == nullptr) {
    std::cerr << "handpick-camera-webrtc: cannot build the pipeline: " << error->message
              << " (install gstreamer1.0-plugins-ugly for x264enc)\n";
    return app::kExitFailure;
  }
  std::uint32_t counter = 0;
  GstElement* encoder = gst_bin_get_by_name(GST_BIN(pipeline), "encoder");
  GstPad* encoder_sink = gst_element_get_static_pad(encoder, "sink");
  gst_pad_add_probe(encoder_sink, GST_PAD_PROBE_TYPE_BUFFER, StampFrame, &counter, nullptr);
  gst_object_unref(encoder_sink);
  gst_object_unref(encoder);
  GstElement* tee = gst_bin_get_by_name(GST_BIN(pipeline), "h264");
  const dds::Participant participant = dds::MakeParticipant(dds_flags);
  camera::CameraSignalLink link(participant, dds_flags.robot_id);
  int status = app::kExitOk;
  {
    camera::WebRtcViewers viewers(pipeline, tee, ViewerOptions(config),
                                  [&link](const camera::OutgoingSignal& s) { link.Send(s); });
    gst_element_set_state(pipeline, GST_STATE_PLAYING);
    std::cout << "camera: streaming " << picture.width << "x" << picture.height << " at "
              << picture.fps << " frames/s for robot '" << dds_flags.robot_id
              << "' over WebRTC (signalling on DDS)" << std::endl;
    while (!g_stop.load()) {
      link.Poll(viewers);
      viewers.DropStale(std::chrono::steady_clock::now());
      if (const std::string bus_error = BusError(pipeline); !bus_error.empty()) {
        std::cerr << "handpick-camera-webrtc: pipeline error: " << bus_error << "\n";
        status = app::kExitFailure;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(tee);
  gst_object_unref(pipeline);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  gst_init(&argc, &argv);
  CLI::App app{
      "handpick-camera-webrtc: a stamped test picture (counter + capture time in its pixels) "
      "as live H.264 video to the console's and dashboard's pages over WebRTC; the signalling "
      "goes over DDS (handpick_camera_signal). --config takes a WebRtcConfig (STUN/TURN).",
      "handpick-camera-webrtc"};
  app.footer(
      "Exit codes: 0 stopped by SIGINT/SIGTERM, 1 the pipeline failed (a GStreamer element "
      "missing or in error), 2 bad command line or configuration.");
  app::CommonFlags common;
  dds::DdsFlags dds_flags;
  PictureOptions picture;
  app::AddCommonFlags(app, common);
  dds::AddDdsFlags(app, dds_flags);
  app.add_option("--width", picture.width, "Picture width, pixels")->check(CLI::Range(320, 1920));
  app.add_option("--height", picture.height, "Picture height, pixels")
      ->check(CLI::Range(240, 1080));
  app.add_option("--fps", picture.fps, "Frames per second")->check(CLI::Range(1, 60));
  app.add_option("--bitrate-kbps", picture.bitrate_kbps, "H.264 bitrate, kbit/s")
      ->check(CLI::Range(100, 20000));
  app.add_option("--keyframe-interval", picture.keyframe_interval, "Frames between key frames")
      ->check(CLI::Range(1, 300));
  return app::RunProgram(app, argc, argv, common, [&] {
    config::WebRtcConfig config;
    config::LoadOver("", common.config_path(), &config);
    if (common.print_config) return app::PrintConfig(config);
    std::signal(SIGINT, OnStopSignal);
    std::signal(SIGTERM, OnStopSignal);
    return Serve(dds_flags, config, picture);
  });
}
