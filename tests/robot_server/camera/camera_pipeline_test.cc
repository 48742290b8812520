// The real GStreamer pipeline on the test source: H.264 access units at the configured rate,
// a key frame first and every keyframe_interval frames, stamps counting up with capture times
// near now; and the tee that viewer branches attach to.
#include "robot_server/camera/camera_pipeline.h"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "shared/config/config_loader.h"
#include "shared/dds/wall_clock.h"

namespace handpick::camera {
namespace {

struct Received {
  bool keyframe;
  FrameStamp stamp;
  std::size_t bytes;
  bool starts_with_start_code;
};

class CameraPipelineTest : public ::testing::Test {
 protected:
  std::vector<Received> Run(const config::CameraConfig& config,
                            std::chrono::milliseconds for_how_long) {
    CameraPipeline pipeline(config, [this](const EncodedFrame& frame) {
      const bool start_code =
          frame.annex_b.size() > 4 && frame.annex_b[0] == 0 && frame.annex_b[1] == 0 &&
          (frame.annex_b[2] == 1 || (frame.annex_b[2] == 0 && frame.annex_b[3] == 1));
      const std::lock_guard lock(mutex_);
      frames_.push_back({frame.keyframe, frame.stamp, frame.annex_b.size(), start_code});
    });
    EXPECT_NE(pipeline.tee(), nullptr);
    EXPECT_NE(pipeline.pipeline(), nullptr);
    const auto error = pipeline.Start(5000);
    EXPECT_FALSE(error.has_value()) << *error;
    std::this_thread::sleep_for(for_how_long);
    EXPECT_FALSE(pipeline.TakeError().has_value());
    pipeline.Stop();
    const std::lock_guard lock(mutex_);
    return frames_;
  }

  std::mutex mutex_;
  std::vector<Received> frames_;
};

TEST_F(CameraPipelineTest, TestSourceStreamsStampedH264) {
  config::CameraConfig config = config::LoadCameraConfig(std::nullopt);
  config.set_keyframe_interval(10);
  const std::int64_t started_us = dds::WallClockMicros();
  const auto frames = Run(config, std::chrono::milliseconds(1500));
  ASSERT_GE(frames.size(), 25u) << "30 fps for 1.5 s";
  EXPECT_TRUE(frames.front().keyframe);
  int keyframes = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_TRUE(frames[i].starts_with_start_code) << "Annex-B";
    EXPECT_EQ(frames[i].stamp.counter, i) << "one stamp per frame, in order";
    EXPECT_GE(frames[i].stamp.capture_time_us, started_us - 1'000'000);
    EXPECT_LE(frames[i].stamp.capture_time_us, dds::WallClockMicros());
    if (frames[i].keyframe) ++keyframes;
  }
  EXPECT_GE(keyframes, static_cast<int>(frames.size()) / 10);
}

TEST_F(CameraPipelineTest, AMissingV4l2DeviceIsAnErrorNotACrash) {
  config::CameraConfig config = config::LoadCameraConfig(std::nullopt);
  config.set_source(config::CAMERA_SOURCE_V4L2);
  config.set_device("/dev/video-handpick-absent");
  CameraPipeline pipeline(config, [](const EncodedFrame&) {});
  const auto error = pipeline.Start(3000);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("video-handpick-absent"), std::string::npos) << *error;
}

TEST(CameraPipelineDescription, NamesTheEncoderSettingsAndTheTee) {
  const std::string description = CameraPipeline::Describe(config::LoadCameraConfig(std::nullopt));
  for (const char* part : {"tune=zerolatency", "bframes=0", "key-int-max=30", "tee name=h264",
                           "appsink name=dds_sink", "videotestsrc"}) {
    EXPECT_NE(description.find(part), std::string::npos) << part << " in " << description;
  }
}

}  // namespace
}  // namespace handpick::camera
