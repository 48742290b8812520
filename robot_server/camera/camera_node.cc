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

WebRtcViewerOptions ViewerOptions(const config::WebRtcConfig& config) {
  WebRtcViewerOptions options;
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

// How often the viewers' signalling is served while streaming, milliseconds.
constexpr std::int64_t kSignalPollMs = 10;
// How often the viewers' statistics are read for congestion control: a few times per receiver
// report (browsers send about one a second, more often while they ask for retransmissions).
constexpr std::int64_t kReportPollUs = 250'000;

}  // namespace

CameraNode::CameraNode(const dds::Participant& participant, CameraNodeOptions options)
    : options_(std::move(options)),
      log_(logging::Get("camera")),
      health_(options_.robot_id, SourceName(options_.config),
              static_cast<std::uint32_t>(options_.config.width()),
              static_cast<std::uint32_t>(options_.config.height()),
              std::int64_t{options_.config.stall_after_ms()} * 1000),
      status_writer_(participant),
      frame_writer_(participant, {.qos = dds::WatcherQos(dds::Role::kTelemetry)}),
      signal_link_(participant, options_.robot_id),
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
  // Best effort: a subscriber that has not acknowledged the last status in time misses it.
  (void)status_writer_.WaitForAcks(std::chrono::milliseconds(500));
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
  viewers_ = std::make_unique<WebRtcViewers>(
      GST_ELEMENT(pipeline.pipeline()), pipeline.tee(), ViewerOptions(options_.config.webrtc()),
      [this](const OutgoingSignal& signal) { signal_link_.Send(signal); });
  if (options_.on_pipeline_started) options_.on_pipeline_started(pipeline);
  const std::int64_t period_us = std::max<std::int64_t>(
      1000, static_cast<std::int64_t>(1e6 / options_.config.status_rate_hz()));
  const std::int64_t give_up_us =
      std::int64_t{options_.config.stall_after_ms() + options_.config.retry_after_ms()} * 1000;
  std::int64_t next_status_us = 0;
  std::int64_t next_report_poll_us = 0;
  SharedEncoderBitrate bitrate(
      {options_.config.min_bitrate_kbps(), options_.config.bitrate_kbps()});
  int encoder_kbps = options_.config.bitrate_kbps();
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
    ServeViewers();
    if (dds::MonotonicMicros() >= next_report_poll_us) {
      next_report_poll_us = dds::MonotonicMicros() + kReportPollUs;
      AdaptBitrate(pipeline, bitrate, &encoder_kbps);
    }
    if (const std::int64_t now_us = dds::MonotonicMicros(); now_us >= next_status_us) {
      next_status_us = now_us + period_us;
      const auto status = health_.Status(now_us, dds::WallClockMicros());
      PublishStatus();
      if (status.state == handpick_CAMERA_STALLED && status.last_frame_age_us > give_up_us &&
          options_.stall_after_s <= 0) {
        log_->warn("camera stalled for {} ms; restarting it", status.last_frame_age_us / 1000);
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(kSignalPollMs));
  }
  viewers_.reset();  // its branches belong to this pipeline
  health_.SetViewers(0);
  pipeline.Stop();
}

void CameraNode::ServeViewers() {
  signal_link_.Poll(*viewers_);
  viewers_->DropStale(std::chrono::steady_clock::now());
  health_.SetViewers(static_cast<std::uint32_t>(viewers_->counts().viewers));
}

void CameraNode::AdaptBitrate(CameraPipeline& pipeline, SharedEncoderBitrate& bitrate,
                              int* encoder_kbps) {
  const std::vector<ViewerReport> reports = viewers_->ReceiverReports();
  viewers_->RequestReceiverReports();  // answered before the next poll
  const int kbps = bitrate.Update(reports, std::chrono::steady_clock::now());
  if (kbps == *encoder_kbps) return;
  double worst_loss = 0;
  for (const ViewerReport& viewer : reports)
    worst_loss = std::max(worst_loss, viewer.report.fraction_lost);
  // Each report moves the rate a little: only reaching a bound is worth an info line.
  const bool at_bound =
      kbps == options_.config.min_bitrate_kbps() || kbps == options_.config.bitrate_kbps();
  log_->log(at_bound ? spdlog::level::info : spdlog::level::debug,
            "encoder bitrate {} -> {} kbit/s ({} viewers, worst loss {:.0f} %)", *encoder_kbps,
            kbps, reports.size(), 100 * worst_loss);
  pipeline.SetBitrate(kbps);
  *encoder_kbps = kbps;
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
