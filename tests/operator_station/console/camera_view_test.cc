// The console's camera tile model: the camera's own state and message, and LOST (with what to
// do) once its status stops arriving for longer than CameraView::kLostAfterUs.
#include "operator_station/console/camera_view.h"

#include <gtest/gtest.h>

#include "shared/dds/text_field.h"

namespace handpick::console {
namespace {

handpick_CameraStatus Status(handpick_CameraState state, const char* message) {
  handpick_CameraStatus status{};
  status.state = state;
  status.frames_per_s = 30;
  status.last_frame_age_us = 20'000;
  dds::SetText(status.message, message);
  return status;
}

TEST(CameraView, NotSeenUntilTheFirstStatus) {
  const CameraView view;
  const auto json = view.Json(1'000'000);
  EXPECT_EQ(json["state"], "NOT_SEEN");
  EXPECT_FALSE(json["ok"]);
  EXPECT_NE(json["message"].get<std::string>().find("handpick-camera"), std::string::npos);
}

TEST(CameraView, ShowsTheCamerasStateAndWhatToDo) {
  CameraView view;
  view.OnCameraStatus(Status(handpick_CAMERA_STREAMING, ""), 1'000'000);
  auto json = view.Json(1'100'000);
  EXPECT_EQ(json["state"], "STREAMING");
  EXPECT_TRUE(json["ok"]);
  EXPECT_EQ(json["frames_per_s"], 30);
  EXPECT_EQ(json["last_frame_age_ms"], 20);
  view.OnCameraStatus(Status(handpick_CAMERA_STALLED, "no frame for 600 ms; check the cable"),
                      1'200'000);
  json = view.Json(1'250'000);
  EXPECT_EQ(json["state"], "STALLED");
  EXPECT_FALSE(json["ok"]);
  EXPECT_EQ(json["message"], "no frame for 600 ms; check the cable");
}

TEST(CameraView, ASilentCameraIsLostWithinOneSecond) {
  CameraView view;
  view.OnCameraStatus(Status(handpick_CAMERA_STREAMING, ""), 1'000'000);
  EXPECT_EQ(view.Json(1'000'000 + CameraView::kLostAfterUs)["state"], "STREAMING");
  const auto json = view.Json(1'000'000 + CameraView::kLostAfterUs + 1);
  EXPECT_EQ(json["state"], "LOST");
  EXPECT_FALSE(json["ok"]);
  EXPECT_NE(json["message"].get<std::string>().find("systemctl status handpick-camera"),
            std::string::npos);
  EXPECT_LT(CameraView::kLostAfterUs, 1'000'000);
}

}  // namespace
}  // namespace handpick::console
