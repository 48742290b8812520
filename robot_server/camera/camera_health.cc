#include "robot_server/camera/camera_health.h"

#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"

namespace handpick::camera {
namespace {

constexpr std::int64_t kRateWindowUs = 1'000'000;

}  // namespace

CameraHealth::CameraHealth(std::string robot_id, std::string source, std::uint32_t width,
                           std::uint32_t height, std::int64_t stall_after_us)
    : robot_id_(std::move(robot_id)),
      source_(std::move(source)),
      width_(width),
      height_(height),
      stall_after_us_(stall_after_us) {}

void CameraHealth::OnFrame(std::int64_t mono_us, std::size_t bytes) {
  const std::lock_guard lock(mutex_);
  recent_[recent_next_] = {mono_us, bytes};
  recent_next_ = (recent_next_ + 1) % recent_.size();
  ++frames_;
  last_frame_mono_us_ = mono_us;
  if (state_ == handpick_CAMERA_STARTING) {
    state_ = handpick_CAMERA_STREAMING;
    message_.clear();
  }
}

void CameraHealth::OnStarting() {
  const std::lock_guard lock(mutex_);
  state_ = handpick_CAMERA_STARTING;
  message_ = "opening " + source_;
  last_frame_mono_us_ = -1;
}

void CameraHealth::OnNoDevice(const std::string& device, const std::string& why) {
  const std::lock_guard lock(mutex_);
  state_ = handpick_CAMERA_NO_DEVICE;
  message_ = "no device " + device + ": " + why +
             "; plug the camera in or set device in the camera config (v4l2-ctl --list-devices)";
}

void CameraHealth::OnFailed(const std::string& why) {
  const std::lock_guard lock(mutex_);
  state_ = handpick_CAMERA_FAILED;
  message_ = "camera " + source_ + " failed: " + why + "; retrying (journalctl -u handpick-camera)";
}

void CameraHealth::OnStopped() {
  const std::lock_guard lock(mutex_);
  state_ = handpick_CAMERA_STOPPED;
  message_ = "the camera process stopped; start handpick-camera (systemctl start handpick-camera)";
}

void CameraHealth::SetViewers(std::uint32_t viewers) {
  const std::lock_guard lock(mutex_);
  viewers_ = viewers;
}

bool CameraHealth::Stalled(std::int64_t now_mono_us) const {
  const std::lock_guard lock(mutex_);
  return StalledLocked(now_mono_us);
}

bool CameraHealth::StalledLocked(std::int64_t now_mono_us) const {
  return state_ == handpick_CAMERA_STREAMING && last_frame_mono_us_ >= 0 &&
         now_mono_us - last_frame_mono_us_ > stall_after_us_;
}

void CameraHealth::Rates(std::int64_t now_mono_us, double* frames_per_s, double* kbps) const {
  std::size_t frames = 0;
  std::size_t bytes = 0;
  for (const FrameRecord& record : recent_) {
    if (record.bytes == 0 || now_mono_us - record.mono_us > kRateWindowUs) continue;
    ++frames;
    bytes += record.bytes;
  }
  *frames_per_s = static_cast<double>(frames);
  *kbps = static_cast<double>(bytes) * 8.0 / 1000.0;
}

handpick_CameraStatus CameraHealth::Status(std::int64_t now_mono_us, std::int64_t wall_us) const {
  auto status = dds::MakeSample<handpick_CameraStatus>(robot_id_);
  const std::lock_guard lock(mutex_);
  status.state = state_;
  std::string message = message_;
  if (StalledLocked(now_mono_us)) {
    status.state = handpick_CAMERA_STALLED;
    message = "no frame from " + source_ + " for " +
              std::to_string((now_mono_us - last_frame_mono_us_) / 1000) +
              " ms; check the camera's cable and power (restarting it)";
  }
  dds::SetText(status.source, source_);
  status.width = width_;
  status.height = height_;
  Rates(now_mono_us, &status.frames_per_s, &status.bitrate_kbps);
  status.viewers = viewers_;
  status.frames_sent = frames_;
  status.last_frame_age_us = last_frame_mono_us_ < 0 ? -1 : now_mono_us - last_frame_mono_us_;
  status.time_us = wall_us;
  dds::SetText(status.message, message);
  return status;
}

}  // namespace handpick::camera
