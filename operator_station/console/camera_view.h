// What the console shows of the robot's camera: its state from handpick_camera_status, and
// "lost" when no status came for kLostAfterUs (the camera process died or the link dropped),
// each with what to do. Pure (times passed in, wall-clock microseconds); not thread-safe.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

#include "handpick_robot.h"

namespace handpick::console {

class CameraView {
 public:
  // The camera publishes its status at 4 Hz: three missed in a row is a lost camera, shown
  // well inside the 1 s the operator is promised.
  static constexpr std::int64_t kLostAfterUs = 750'000;

  void OnCameraStatus(const handpick_CameraStatus& sample, std::int64_t now_us);

  // {"state": "STREAMING" | "STALLED" | "NO_DEVICE" | ... | "LOST" | "NOT_SEEN", "ok": bool,
  //  "frames_per_s", "bitrate_kbps", "viewers", "last_frame_age_ms", "message"}.
  nlohmann::json Json(std::int64_t now_us) const;

 private:
  std::optional<handpick_CameraStatus> status_;
  std::int64_t received_us_ = 0;
};

}  // namespace handpick::console
