// handpick-camera as a process over real DDS on loopback, with the test source: it streams
// and says so with a sane frame rate, publishes its frames, reports a missing V4L2 device
// clearly without dying, shows a stall within 1 s, refuses bad configs with file, line and
// field, and recovers when restarted after a kill.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <thread>

#include "handpick_robot.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/dds/text_field.h"
#include "tests/support/built_program.h"
#include "tests/support/child_process.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/process_run.h"

namespace handpick::camera {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;

constexpr char kRobotId[] = "cam1";

class CameraProcessTest : public ::testing::Test {
 protected:
  void UseDomain(int test_case) {
    domain_ = testing::TestDomain(test_case);
    participant_ =
        std::make_unique<dds::Participant>(dds::MakeParticipant(testing::LoopbackFlags(domain_)));
    statuses_ = std::make_unique<dds::Reader<handpick_CameraStatus>>(*participant_);
    frames_ = std::make_unique<dds::Reader<handpick_CameraFrame>>(
        *participant_, dds::ReaderOptions{.qos = dds::WatcherQos(dds::Role::kTelemetry)});
  }

  std::unique_ptr<ChildProcess> StartCamera(std::vector<std::string> args) {
    args.insert(args.end(), {"--robot-id", kRobotId});
    const auto dds_args = testing::LoopbackArgs(domain_);
    args.insert(args.end(), dds_args.begin(), dds_args.end());
    return std::make_unique<ChildProcess>(testing::BuiltProgram(HANDPICK_CAMERA_PROGRAM), args);
  }

  // The first status matching `wanted` within `timeout`, or nullopt.
  std::optional<handpick_CameraStatus> WaitForStatus(
      const std::function<bool(const handpick_CameraStatus&)>& wanted,
      std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      auto taken = statuses_->Take();
      if (taken.ok()) {
        for (const auto& status : taken->samples) {
          last_ = status;
          if (wanted(status)) return status;
        }
      }
      std::this_thread::sleep_for(20ms);
    }
    return std::nullopt;
  }

  std::optional<handpick_CameraStatus> WaitForState(handpick_CameraState state,
                                                    std::chrono::milliseconds timeout) {
    return WaitForStatus([state](const auto& s) { return s.state == state; }, timeout);
  }

  std::string Last() const {
    return "last status: state " + std::to_string(last_.state) + " message '" +
           std::string(dds::TextOf(last_.message)) + "'";
  }

  std::uint32_t domain_ = 0;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Reader<handpick_CameraStatus>> statuses_;
  std::unique_ptr<dds::Reader<handpick_CameraFrame>> frames_;
  handpick_CameraStatus last_{};
};

TEST_F(CameraProcessTest, StreamsTheTestSourceAndSaysSo) {
  UseDomain(0);
  auto camera = StartCamera({"--test-source"});
  const auto streaming = WaitForStatus(
      [](const auto& s) { return s.state == handpick_CAMERA_STREAMING && s.frames_per_s >= 20; },
      20s);
  ASSERT_TRUE(streaming) << Last();
  EXPECT_LE(streaming->frames_per_s, 35);
  EXPECT_GT(streaming->bitrate_kbps, 50);
  EXPECT_EQ(streaming->width, 640u);
  EXPECT_LT(streaming->last_frame_age_us, 200'000);
  EXPECT_STREQ(dds::TextOf(streaming->message).data(), "") << "nothing to do while streaming";
  // Its frames arrive too: H.264 Annex-B, counting up, a key frame among them.
  std::uint64_t frames = 0;
  bool keyframe = false;
  std::uint64_t last_seq = 0;
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < deadline && (frames < 40 || !keyframe)) {
    auto taken = frames_->Take();
    ASSERT_TRUE(taken.ok());
    for (const auto& frame : taken->samples) {
      ASSERT_GE(frame.data._length, 4u);
      EXPECT_EQ(frame.data._buffer[2] | frame.data._buffer[3], 1) << "Annex-B start code";
      if (frames > 0) {
        EXPECT_GT(frame.seq, last_seq);
      }
      last_seq = frame.seq;
      keyframe = keyframe || frame.keyframe;
      ++frames;
    }
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GE(frames, 40u);
  EXPECT_TRUE(keyframe);
}

TEST_F(CameraProcessTest, AMissingDeviceIsReportedAndRetriedWithoutACrash) {
  UseDomain(1);
  auto camera = StartCamera({"--device", "/dev/video-handpick-absent"});
  const auto missing = WaitForState(handpick_CAMERA_NO_DEVICE, 20s);
  ASSERT_TRUE(missing) << Last();
  const std::string message(dds::TextOf(missing->message));
  EXPECT_EQ(message.rfind("no device /dev/video-handpick-absent: ", 0), 0u) << message;
  EXPECT_NE(message.find("plug the camera in"), std::string::npos) << message;
  std::this_thread::sleep_for(2s);
  EXPECT_FALSE(camera->WaitForExit(0ms).has_value()) << "it keeps retrying";
  EXPECT_TRUE(WaitForState(handpick_CAMERA_NO_DEVICE, 2s)) << "and keeps saying so";
}

TEST_F(CameraProcessTest, AStallShowsWithinOneSecond) {
  UseDomain(2);
  auto camera = StartCamera({"--test-source", "--simulate-stall-after", "3"});
  ASSERT_TRUE(WaitForState(handpick_CAMERA_STREAMING, 20s)) << Last();
  const auto stalled = WaitForState(handpick_CAMERA_STALLED, 10s);
  ASSERT_TRUE(stalled) << Last();
  EXPECT_LE(stalled->last_frame_age_us, 1'000'000) << "the first stalled status came late";
  EXPECT_NE(std::string(dds::TextOf(stalled->message)).find("check the camera"), std::string::npos);
}

TEST_F(CameraProcessTest, ARestartAfterAKillRecovers) {
  UseDomain(3);
  auto camera = StartCamera({"--test-source"});
  ASSERT_TRUE(WaitForState(handpick_CAMERA_STREAMING, 20s)) << Last();
  camera->Signal(SIGKILL);
  ASSERT_TRUE(camera->WaitForExit(5s).has_value());
  camera = StartCamera({"--test-source"});
  const auto again = WaitForStatus(
      [](const auto& s) {
        return s.state == handpick_CAMERA_STREAMING && s.frames_sent > 0 && s.frames_sent < 100;
      },
      20s);
  EXPECT_TRUE(again) << "the new process streams from its own first frame; " << Last();
}

// A config file with `text`, run with --print-config: the exit code and stderr.
testing::ProcessResult RunWithConfig(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("handpick-camera-test-" + std::to_string(::getpid()) + ".pbtxt");
  std::ofstream(path) << text;
  auto result = testing::RunProcess(testing::BuiltProgram(HANDPICK_CAMERA_PROGRAM),
                                    {"--config", path.string(), "--print-config"}, 30s);
  std::filesystem::remove(path);
  return result;
}

TEST(CameraConfigRefusal, BadValuesNameFileLineAndField) {
  const auto format = RunWithConfig("width: 640\nformat: CAMERA_FORMAT_H265\n");
  EXPECT_EQ(format.exit_code, 2);
  // protobuf's parser places an unknown enum value at the token after it (here line 3).
  EXPECT_NE(format.err.find(".pbtxt:"), std::string::npos) << format.err;
  EXPECT_NE(format.err.find("\"CAMERA_FORMAT_H265\" for field \"format\""), std::string::npos)
      << format.err;

  const auto odd = RunWithConfig("source: CAMERA_SOURCE_V4L2\nheight: 480\nwidth: 641\n");
  EXPECT_EQ(odd.exit_code, 2);
  EXPECT_NE(odd.err.find(".pbtxt:3:"), std::string::npos) << odd.err;
  EXPECT_NE(odd.err.find("width: 641 is odd"), std::string::npos) << odd.err;

  const auto small = RunWithConfig("height: 100\n");
  EXPECT_EQ(small.exit_code, 2);
  EXPECT_NE(small.err.find(".pbtxt:1:"), std::string::npos) << small.err;
  EXPECT_NE(small.err.find("height"), std::string::npos) << small.err;

  const auto device = RunWithConfig("source: CAMERA_SOURCE_V4L2\ndevice: \"video0\"\n");
  EXPECT_EQ(device.exit_code, 2);
  EXPECT_NE(device.err.find(".pbtxt:2:"), std::string::npos) << device.err;
  EXPECT_NE(device.err.find("device"), std::string::npos) << device.err;

  const auto floor = RunWithConfig("bitrate_kbps: 800\nmin_bitrate_kbps: 900\n");
  EXPECT_EQ(floor.exit_code, 2);
  EXPECT_NE(floor.err.find(".pbtxt:2:"), std::string::npos) << floor.err;
  EXPECT_NE(floor.err.find("min_bitrate_kbps: 900 is above bitrate_kbps (800)"), std::string::npos)
      << floor.err;
}

}  // namespace
}  // namespace handpick::camera
