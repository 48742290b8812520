#include "operator_station/console/camera_view.h"

#include <string>

#include "shared/dds/text_field.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::console {

void CameraView::OnCameraStatus(const handpick_CameraStatus& sample, std::int64_t now_us) {
  status_ = sample;
  received_us_ = now_us;
}

nlohmann::json CameraView::Json(std::int64_t now_us) const {
  if (!status_) {
    return {{"state", "NOT_SEEN"},
            {"ok", false},
            {"message",
             "no camera status yet: is handpick-camera running on the robot? "
             "(systemctl status handpick-camera)"}};
  }
  const std::int64_t silent_us = now_us - received_us_;
  const bool lost = silent_us > kLostAfterUs;
  std::string state(wire::WithoutPrefix(wire::CameraStateName(status_->state)));
  std::string message(dds::TextOf(status_->message));
  if (lost) {
    state = "LOST";
    message = "no camera status for " + std::to_string(silent_us / 1000) +
              " ms: the camera process stopped or the link dropped; check "
              "systemctl status handpick-camera on the robot";
  }
  const double age_ms = status_->last_frame_age_us < 0
                            ? -1.0
                            : static_cast<double>(status_->last_frame_age_us) / 1000.0;
  return {{"state", state},
          {"ok", !lost && status_->state == handpick_CAMERA_STREAMING},
          {"frames_per_s", status_->frames_per_s},
          {"bitrate_kbps", status_->bitrate_kbps},
          {"viewers", status_->viewers},
          {"last_frame_age_ms", age_ms},
          {"message", message}};
}

}  // namespace handpick::console
