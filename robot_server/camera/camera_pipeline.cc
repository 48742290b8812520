#include "robot_server/camera/camera_pipeline.h"

#include <gst/video/video.h>

#include <memory>
#include <stdexcept>

#include "shared/dds/link_clock.h"
#include "shared/dds/wall_clock.h"

namespace handpick::camera {
namespace {

using config::CameraConfig;

std::string RawCaps(const char* media, const CameraConfig& config, const char* format) {
  std::string caps = std::string(media) + ",width=" + std::to_string(config.width()) +
                     ",height=" + std::to_string(config.height()) +
                     ",framerate=" + std::to_string(config.frame_rate()) + "/1";
  if (format != nullptr) caps += std::string(",format=") + format;
  return caps;
}

std::string SourceDescription(const CameraConfig& config) {
  if (config.source() == config::CAMERA_SOURCE_TEST) {
    // A live source (paced by the clock), scrolling so the encoder sees motion.
    return "videotestsrc is-live=true pattern=smpte horizontal-speed=4 ! " +
           RawCaps("video/x-raw", config, "I420");
  }
  const std::string v4l2 = "v4l2src device=\"" + config.device() + "\" ! ";
  switch (config.format()) {
    case config::CAMERA_FORMAT_MJPG:
      return v4l2 + RawCaps("image/jpeg", config, nullptr) + " ! jpegdec";
    case config::CAMERA_FORMAT_I420:
      return v4l2 + RawCaps("video/x-raw", config, "I420");
    case config::CAMERA_FORMAT_NV12:
      return v4l2 + RawCaps("video/x-raw", config, "NV12");
    default:
      return v4l2 + RawCaps("video/x-raw", config, "YUY2");
  }
}

std::string EncoderDescription(const CameraConfig& config) {
  return "x264enc name=encoder tune=zerolatency speed-preset=ultrafast bframes=0 threads=1 "
         "key-int-max=" +
         std::to_string(config.keyframe_interval()) +
         " bitrate=" + std::to_string(config.bitrate_kbps()) +
         " ! video/x-h264,profile=constrained-baseline ! h264parse config-interval=-1"
         " ! video/x-h264,stream-format=byte-stream,alignment=au";
}

// The reference-timestamp kind that carries a frame's capture time through the encoder.
GstCaps* CaptureTimeCaps() {
  static GstCaps* const caps = gst_caps_new_empty_simple("timestamp/x-unix");
  return caps;
}

void EnsureGstreamer() {
  static std::once_flag once;
  std::call_once(once, [] { gst_init(nullptr, nullptr); });
}

// The text of the first ERROR (or EOS) message on `bus` within `timeout`, or nullopt.
std::optional<std::string> PopError(GstBus* bus, GstClockTime timeout) {
  GstMessage* message = gst_bus_timed_pop_filtered(
      bus, timeout, static_cast<GstMessageType>(GST_MESSAGE_ERROR | GST_MESSAGE_EOS));
  if (message == nullptr) return std::nullopt;
  std::string text = "the camera stream ended";
  if (GST_MESSAGE_TYPE(message) == GST_MESSAGE_ERROR) {
    GError* error = nullptr;
    gchar* debug = nullptr;
    gst_message_parse_error(message, &error, &debug);
    text = error != nullptr ? error->message : "unknown GStreamer error";
    g_clear_error(&error);
    g_free(debug);
  }
  gst_message_unref(message);
  return text;
}

// The buffer's capture instant as (wall, monotonic) microseconds: now minus its age on the
// pipeline clock, so a camera's driver latency before the stamp is accounted for.
std::pair<std::int64_t, std::int64_t> CaptureTimes(GstElement* element, GstClockTime pts) {
  const std::int64_t wall = dds::WallClockMicros();
  const std::int64_t mono = dds::MonotonicMicros();
  GstClock* clock = gst_element_get_clock(element);
  if (clock == nullptr || !GST_CLOCK_TIME_IS_VALID(pts)) {
    if (clock != nullptr) gst_object_unref(clock);
    return {wall, mono};
  }
  const GstClockTime now = gst_clock_get_time(clock);
  gst_object_unref(clock);
  const GstClockTime running = gst_element_get_base_time(element) + pts;
  const std::int64_t age_us = now > running ? static_cast<std::int64_t>((now - running) / 1000) : 0;
  return {wall - age_us, mono - age_us};
}

}  // namespace

std::string CameraPipeline::Describe(const CameraConfig& config) {
  return SourceDescription(config) + " ! valve name=fault_valve drop=false" +
         " ! videoconvert ! video/x-raw,format=I420 ! " + EncoderDescription(config) +
         " ! tee name=h264 allow-not-linked=true"
         " h264. ! queue name=dds_queue leaky=downstream max-size-buffers=30"
         " ! appsink name=dds_sink sync=false max-buffers=30 drop=true emit-signals=false";
}

CameraPipeline::CameraPipeline(const CameraConfig& config, FrameCallback on_frame)
    : on_frame_(std::move(on_frame)) {
  EnsureGstreamer();
  GError* error = nullptr;
  pipeline_ = gst_parse_launch(Describe(config).c_str(), &error);
  if (pipeline_ == nullptr || error != nullptr) {
    const std::string text = error != nullptr ? error->message : "gst_parse_launch failed";
    g_clear_error(&error);
    if (pipeline_ != nullptr) gst_object_unref(pipeline_);
    throw std::runtime_error("camera pipeline cannot be built: " + text +
                             "; install the GStreamer plugins (deploy/install-deps.sh --demo)");
  }
  tee_ = gst_bin_get_by_name(GST_BIN(pipeline_), "h264");
  GstElement* encoder = gst_bin_get_by_name(GST_BIN(pipeline_), "encoder");
  GstPad* encoder_input = gst_element_get_static_pad(encoder, "sink");
  gst_pad_add_probe(encoder_input, GST_PAD_PROBE_TYPE_BUFFER, &CameraPipeline::OnRawFrame, this,
                    nullptr);
  gst_object_unref(encoder_input);
  gst_object_unref(encoder);
  GstElement* sink = gst_bin_get_by_name(GST_BIN(pipeline_), "dds_sink");
  GstAppSinkCallbacks callbacks{};
  callbacks.new_sample = &CameraPipeline::OnEncodedSample;
  gst_app_sink_set_callbacks(GST_APP_SINK(sink), &callbacks, this, nullptr);
  gst_object_unref(sink);
}

CameraPipeline::~CameraPipeline() {
  Stop();
  gst_object_unref(tee_);
  gst_object_unref(pipeline_);
}

std::optional<std::string> CameraPipeline::Start(int timeout_ms) {
  GstBus* bus = gst_element_get_bus(pipeline_);
  gst_bus_set_flushing(bus, TRUE);  // drop what an earlier run left
  gst_bus_set_flushing(bus, FALSE);
  std::optional<std::string> error;
  if (gst_element_set_state(pipeline_, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE) {
    error = PopError(bus, 0).value_or("the pipeline refused to start");
  } else if (gst_element_get_state(pipeline_, nullptr, nullptr,
                                   static_cast<GstClockTime>(timeout_ms) * GST_MSECOND) ==
             GST_STATE_CHANGE_FAILURE) {
    error = PopError(bus, 0).value_or("the pipeline failed while starting");
  }
  gst_object_unref(bus);
  if (error) Stop();
  return error;
}

void CameraPipeline::SetSourceBlocked(bool blocked) {
  GstElement* valve = gst_bin_get_by_name(GST_BIN(pipeline_), "fault_valve");
  g_object_set(valve, "drop", blocked ? TRUE : FALSE, nullptr);
  gst_object_unref(valve);
}

void CameraPipeline::SetBitrate(int kbps) {
  // x264enc reconfigures its rate control on the fly when the property changes.
  GstElement* encoder = gst_bin_get_by_name(GST_BIN(pipeline_), "encoder");
  g_object_set(encoder, "bitrate", static_cast<guint>(kbps), nullptr);
  gst_object_unref(encoder);
}

void CameraPipeline::Stop() { gst_element_set_state(pipeline_, GST_STATE_NULL); }

std::optional<std::string> CameraPipeline::TakeError() {
  GstBus* bus = gst_element_get_bus(pipeline_);
  auto error = PopError(bus, 0);
  gst_object_unref(bus);
  return error;
}

GstPadProbeReturn CameraPipeline::OnRawFrame(GstPad* pad, GstPadProbeInfo* info, gpointer self) {
  static_cast<CameraPipeline*>(self)->StampRawFrame(pad, info);
  return GST_PAD_PROBE_OK;
}

void CameraPipeline::StampRawFrame(GstPad* pad, GstPadProbeInfo* info) {
  GstBuffer* buffer = gst_buffer_make_writable(GST_PAD_PROBE_INFO_BUFFER(info));
  GST_PAD_PROBE_INFO_DATA(info) = buffer;
  GstCaps* caps = gst_pad_get_current_caps(pad);
  GstVideoInfo video_info;
  const bool known = caps != nullptr && gst_video_info_from_caps(&video_info, caps);
  if (caps != nullptr) gst_caps_unref(caps);
  GstVideoFrame frame;
  if (!known || !gst_video_frame_map(&frame, &video_info, buffer, GST_MAP_WRITE)) return;
  const auto [wall_us, mono_us] = CaptureTimes(pipeline_, GST_BUFFER_PTS(buffer));
  const FrameStamp stamp{next_counter_++, wall_us};
  auto plane = [&frame](int index) {
    return Plane{static_cast<std::uint8_t*>(GST_VIDEO_FRAME_PLANE_DATA(&frame, index)),
                 GST_VIDEO_FRAME_PLANE_STRIDE(&frame, index),
                 GST_VIDEO_FRAME_COMP_WIDTH(&frame, index),
                 GST_VIDEO_FRAME_COMP_HEIGHT(&frame, index)};
  };
  DrawStamp(stamp, plane(0), plane(1), plane(2));
  gst_video_frame_unmap(&frame);
  // The encoder retimes its output, so the frame carries its capture time as a meta (which
  // the encoder and parser copy) and the stamp is found again by it.
  gst_buffer_add_reference_timestamp_meta(
      buffer, CaptureTimeCaps(), static_cast<GstClockTime>(wall_us) * 1000, GST_CLOCK_TIME_NONE);
  const std::lock_guard lock(pending_mutex_);
  pending_[pending_next_] = {static_cast<GstClockTime>(wall_us), stamp, mono_us};
  pending_next_ = (pending_next_ + 1) % pending_.size();
}

GstFlowReturn CameraPipeline::OnEncodedSample(GstAppSink* sink, gpointer self) {
  GstSample* sample = gst_app_sink_pull_sample(sink);
  if (sample == nullptr) return GST_FLOW_EOS;
  static_cast<CameraPipeline*>(self)->DeliverEncoded(gst_sample_get_buffer(sample));
  gst_sample_unref(sample);
  return GST_FLOW_OK;
}

CameraPipeline::PendingStamp CameraPipeline::TakePendingStamp(GstClockTime capture_us) {
  if (!GST_CLOCK_TIME_IS_VALID(capture_us)) return {};
  const std::lock_guard lock(pending_mutex_);
  for (PendingStamp& pending : pending_) {
    if (pending.capture_us == capture_us) {
      PendingStamp found = pending;
      pending.capture_us = GST_CLOCK_TIME_NONE;
      return found;
    }
  }
  return {};
}

void CameraPipeline::DeliverEncoded(GstBuffer* buffer) {
  GstMapInfo map;
  if (buffer == nullptr || !gst_buffer_map(buffer, &map, GST_MAP_READ)) return;
  GstReferenceTimestampMeta* meta =
      gst_buffer_get_reference_timestamp_meta(buffer, CaptureTimeCaps());
  const PendingStamp pending =
      TakePendingStamp(meta != nullptr ? meta->timestamp / 1000 : GST_CLOCK_TIME_NONE);
  EncodedFrame frame{{map.data, map.size},
                     !GST_BUFFER_FLAG_IS_SET(buffer, GST_BUFFER_FLAG_DELTA_UNIT),
                     pending.stamp,
                     pending.capture_mono_us};
  on_frame_(frame);
  gst_buffer_unmap(buffer, &map);
}

}  // namespace handpick::camera
