#include "robot_server/camera/camera_node.h"

#include <filesystem>
#include <thread>

#include "shared/app/program.h"
#include "shared/dds/link_clock.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"

namespace handpick::camera {
namespace {

std::string SourceName(const config::CameraConfig& config) {
  return config.source() == config::CAMERA_SOURCE_TEST ? "test pattern" : config.device();
}

}  // namespace

CameraNode::CameraNode(const dds::Participant& participant, CameraNodeOptions options)
    : options_(std::move(options)),
      log_(logging::Get("camera")),
      health_(options_.robot_id, SourceName(options_.config),
              static_cast<std::uint32_t>(options_.config.width()),
              static_cast<std::uint32_t>(options_.config.height()),
              std::int64_t{options_.config.stall_after_ms()} * 1000),
      status_writer_(participant),
      frame_writer_(participant),
      frame_sample_(dds::MakeSample<handpick_CameraFrame>(options_.robot_id)) {
  frame_sample_.width = static_cast<std::uint32_t>(options_.config.width());
  frame_sample_.height = static_cast<std::uint32_t>(options_.config.height());
  dds::SetText(frame_sample_.format, "h264");
}

int CameraNode::Run(const std::atomic<bool>& stop) {
  started_mono_us_ = dds::MonotonicMicros();
  const std::int64_t end_mono_us =
      options_.run_seconds > 0
          ? started_mono_us_ + static_cast<std::int64_t>(options_.run_seconds * 1e6)
          : INT64_MAX;
  log_->info("camera {} {}x{} at {} fps: {}", SourceName(options_.config), options_.config.width(),
             options_.config.height(), options_.config.frame_rate(),
             CameraPipeline::Describe(options_.config));
  while (!stop.load() && dds::MonotonicMicros() < end_mono_us) {
    if (!DeviceMissing()) RunPipelineOnce(stop, end_mono_us);
    if (!WaitPublishing(options_.config.retry_after_ms(), stop, end_mono_us)) break;
  }
  health_.OnStopped();
  PublishStatus();
  status_writer_.WaitForAcks(std::chrono::milliseconds(500));
  return app::kExitOk;
}

bool CameraNode::DeviceMissing() {
  if (options_.config.source() != config::CAMERA_SOURCE_V4L2) return false;
  std::error_code error;
  if (std::filesystem::exists(options_.config.device(), error)) return false;
  health_.OnNoDevice(options_.config.device(), "it does not exist");
  log_->warn("no device {}; retrying every {} ms", options_.config.device(),
             options_.config.retry_after_ms());
  return true;
}

void CameraNode::RunPipelineOnce(const std::atomic<bool>& stop, std::int64_t end_mono_us) {
  health_.OnStarting();
  PublishStatus();
  CameraPipeline pipeline(options_.config, [this](const EncodedFrame& frame) { OnFrame(frame); });
  if (const auto error = pipeline.Start(5000)) {
    if (DeviceMissing()) return;
    health_.OnFailed(*error);
    log_->warn("camera did not start: {}", *error);
    return;
  }
  if (options_.on_pipeline_started) options_.on_pipeline_started(pipeline);
  const std::int64_t period_ms = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(1000.0 / options_.config.status_rate_hz()));
  const std::int64_t give_up_us =
      std::int64_t{options_.config.stall_after_ms() + options_.config.retry_after_ms()} * 1000;
  while (!stop.load() && dds::MonotonicMicros() < end_mono_us) {
    if (options_.stall_after_s > 0 &&
        dds::MonotonicMicros() - started_mono_us_ > options_.stall_after_s * 1e6) {
      pipeline.SetSourceBlocked(true);
    }
    if (const auto error = pipeline.TakeError()) {
      health_.OnFailed(*error);
      log_->warn("camera failed while streaming: {}", *error);
      break;
    }
    const auto status = health_.Status(dds::MonotonicMicros(), dds::WallClockMicros());
    PublishStatus();
    if (status.state == handpick_CAMERA_STALLED && status.last_frame_age_us > give_up_us &&
        options_.stall_after_s <= 0) {
      log_->warn("camera stalled for {} ms; restarting it", status.last_frame_age_us / 1000);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
  }
  pipeline.Stop();
}

bool CameraNode::WaitPublishing(std::int64_t ms, const std::atomic<bool>& stop,
                                std::int64_t end_mono_us) {
  const std::int64_t period_ms = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(1000.0 / options_.config.status_rate_hz()));
  for (std::int64_t waited = 0; waited < ms; waited += period_ms) {
    if (stop.load() || dds::MonotonicMicros() >= end_mono_us) return false;
    PublishStatus();
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min(period_ms, ms - waited)));
  }
  return !stop.load();
}

void CameraNode::PublishStatus() {
  const auto status = health_.Status(dds::MonotonicMicros(), dds::WallClockMicros());
  if (const dds::Status written = status_writer_.Write(status); !written.ok()) {
    log_->warn("camera status not sent: {}", written.message());
  }
}

void CameraNode::OnFrame(const EncodedFrame& frame) {
  health_.OnFrame(dds::MonotonicMicros(), frame.annex_b.size());
  if (!options_.config.publish_frames()) return;
  if (frame.annex_b.size() > handpick_CAMERA_FRAME_BYTES_MAX) {
    if (frames_too_large_++ % 100 == 0) {
      log_->warn("a {} byte frame exceeds the wire's {} bytes; lower camera bitrate_kbps",
                 frame.annex_b.size(), handpick_CAMERA_FRAME_BYTES_MAX);
    }
    return;
  }
  frame_sample_.seq = frame.stamp.counter;
  frame_sample_.capture_time_us = frame.stamp.capture_time_us;
  frame_sample_.capture_mono_us = frame.capture_mono_us;
  frame_sample_.keyframe = frame.keyframe;
  // A view of GStreamer's mapped buffer: written (serialised) before the buffer is released.
  frame_sample_.data._buffer = const_cast<std::uint8_t*>(frame.annex_b.data());
  frame_sample_.data._length = static_cast<std::uint32_t>(frame.annex_b.size());
  frame_sample_.data._maximum = frame_sample_.data._length;
  frame_sample_.data._release = false;
  if (const dds::Status written = frame_writer_.Write(frame_sample_); !written.ok()) {
    log_->debug("camera frame not sent: {}", written.message());
  }
}

}  // namespace handpick::camera
