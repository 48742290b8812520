// The camera's health from its frames: streaming with the rate and bitrate of the last second,
// stalled once the newest frame is older than the limit, and the states the node reports, each
// with a message saying what to do.
#include "robot_server/camera/camera_health.h"

#include <gtest/gtest.h>

#include <string>

#include "shared/dds/text_field.h"

namespace handpick::camera {
namespace {

constexpr std::int64_t kStallUs = 500'000;

std::string MessageOf(const handpick_CameraStatus& status) {
  return std::string(dds::TextOf(status.message));
}

TEST(CameraHealth, StreamsAtTheRateOfItsFrames) {
  CameraHealth health("arm1", "test pattern", 640, 480, kStallUs);
  health.OnStarting();
  EXPECT_EQ(health.Status(0, 0).state, handpick_CAMERA_STARTING);
  EXPECT_EQ(health.Status(0, 0).last_frame_age_us, -1);
  for (int i = 0; i < 60; ++i) health.OnFrame(i * 33'333, 5000);  // 2 s at 30 fps
  const auto status = health.Status(60 * 33'333, 123);
  EXPECT_EQ(status.state, handpick_CAMERA_STREAMING);
  EXPECT_NEAR(status.frames_per_s, 30, 1);
  EXPECT_NEAR(status.bitrate_kbps, 30 * 5000 * 8 / 1000.0, 10);
  EXPECT_EQ(status.frames_sent, 60u);
  EXPECT_EQ(status.time_us, 123);
  EXPECT_EQ(MessageOf(status), "");
  EXPECT_STREQ(dds::TextOf(status.robot_id).data(), "arm1");
}

TEST(CameraHealth, AStreamingCameraWithoutFramesStalls) {
  CameraHealth health("arm1", "/dev/video0", 640, 480, kStallUs);
  health.OnStarting();
  health.OnFrame(1'000'000, 5000);
  EXPECT_FALSE(health.Stalled(1'000'000 + kStallUs));
  EXPECT_TRUE(health.Stalled(1'000'000 + kStallUs + 1));
  const auto status = health.Status(1'700'000, 0);
  EXPECT_EQ(status.state, handpick_CAMERA_STALLED);
  EXPECT_EQ(status.last_frame_age_us, 700'000);
  EXPECT_EQ(MessageOf(status).rfind("no frame from /dev/video0 for 700 ms", 0), 0u)
      << MessageOf(status);
  health.OnFrame(1'800'000, 5000);
  EXPECT_EQ(health.Status(1'800'000, 0).state, handpick_CAMERA_STREAMING) << "recovers";
}

TEST(CameraHealth, NoDeviceFailedAndStoppedSayWhatToDo) {
  CameraHealth health("arm1", "/dev/video3", 640, 480, kStallUs);
  health.OnNoDevice("/dev/video3", "it does not exist");
  auto status = health.Status(0, 0);
  EXPECT_EQ(status.state, handpick_CAMERA_NO_DEVICE);
  EXPECT_EQ(MessageOf(status).rfind("no device /dev/video3: it does not exist; plug", 0), 0u);
  health.OnFailed("Device is busy");
  status = health.Status(0, 0);
  EXPECT_EQ(status.state, handpick_CAMERA_FAILED);
  EXPECT_NE(MessageOf(status).find("Device is busy"), std::string::npos);
  EXPECT_FALSE(health.Stalled(10'000'000)) << "only a streaming camera stalls";
  health.OnStopped();
  EXPECT_EQ(health.Status(0, 0).state, handpick_CAMERA_STOPPED);
}

TEST(CameraHealth, CountsViewers) {
  CameraHealth health("arm1", "test pattern", 640, 480, kStallUs);
  health.SetViewers(3);
  EXPECT_EQ(health.Status(0, 0).viewers, 3u);
}

}  // namespace
}  // namespace handpick::camera
