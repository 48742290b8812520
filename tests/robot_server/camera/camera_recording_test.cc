// The camera in an MCAP recording: handpick-camera (test source) recorded by
// `handpick-monitor record` gives a "/<robot>/video" channel of foxglove.CompressedVideo that
// ffprobe and ffmpeg decode frame by frame: as many frames as messages, and the counter and
// capture time read back from each decoded picture's stamp match the message's timestamp;
// replay republishes it as camera frames.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "foxglove/CompressedVideo.pb.h"
#include "robot_server/camera/frame_stamp.h"
#include "shared/mcap/mcap_reader.h"
#include "shared/telemetry/foxglove_convert.h"
#include "tests/support/built_program.h"
#include "tests/support/child_process.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/process_run.h"

namespace handpick::camera {
namespace {

using namespace std::chrono_literals;

constexpr char kFfmpeg[] = "/usr/bin/ffmpeg";
constexpr char kFfprobe[] = "/usr/bin/ffprobe";
constexpr int kWidth = 640;
constexpr int kHeight = 480;

struct VideoMessage {
  std::int64_t timestamp_us;
  std::string data;
};

// The video messages of `channel`, from the first key frame on.
std::vector<VideoMessage> VideoFrom(const std::filesystem::path& mcap, const std::string& channel) {
  auto reader = mcap::McapReader::FromFile(mcap);
  std::vector<VideoMessage> video;
  while (auto message = reader.Next()) {
    if (message->channel == nullptr || message->channel->topic != channel) continue;
    EXPECT_EQ(message->channel->message_encoding, "protobuf");
    foxglove::CompressedVideo frame;
    EXPECT_TRUE(frame.ParseFromArray(message->data.data(), static_cast<int>(message->data.size())));
    EXPECT_EQ(frame.format(), "h264");
    EXPECT_EQ(frame.frame_id(), "cam1/camera");
    if (video.empty() && !telemetry::ContainsH264Idr(frame.data())) continue;
    video.push_back(
        {frame.timestamp().seconds() * 1'000'000 + frame.timestamp().nanos() / 1000, frame.data()});
  }
  return video;
}

// `handpick-monitor replay` republishes the video channel as handpick_camera_frame samples
// (seen by `echo camera_frame`), starting at the recording's first frame.
void ExpectReplayedAsCameraFrames(const std::filesystem::path& mcap) {
  const auto dds_args = testing::LoopbackArgs(testing::TestDomain(1));
  auto with_dds = [&](std::vector<std::string> args) {
    args.insert(args.end(), dds_args.begin(), dds_args.end());
    return args;
  };
  const std::string monitor = testing::BuiltProgram(HANDPICK_MONITOR_PROGRAM);
  testing::ChildProcess echo(monitor, with_dds({"echo", "camera_frame", "--json", "--count", "3"}));
  testing::ChildProcess replay(monitor, with_dds({"replay", mcap.string(), "--loop"}));
  for (int i = 0; i < 3; ++i) {
    const auto line = echo.ReadLine(30s);
    ASSERT_TRUE(line) << "no replayed camera frame";
    const auto frame = nlohmann::json::parse(*line);
    EXPECT_EQ(frame.value("format", ""), "h264") << *line;
    EXPECT_EQ(frame.value("robot_id", ""), "cam1") << *line;
    EXPECT_GT(frame.value("bytes", 0), 0) << *line;
  }
  replay.Signal(SIGTERM);
}

TEST(CameraRecording, TheRecordedVideoDecodesFrameByFrameWithItsStamps) {
  if (!std::filesystem::exists(kFfmpeg) || !std::filesystem::exists(kFfprobe)) {
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (deploy/install-deps.sh installs ffmpeg)";
  }
  const std::uint32_t domain = testing::TestDomain(0);
  auto dds_args = testing::LoopbackArgs(domain);
  std::vector<std::string> camera_args = {"--test-source", "--robot-id", "cam1"};
  camera_args.insert(camera_args.end(), dds_args.begin(), dds_args.end());
  testing::ChildProcess camera(testing::BuiltProgram(HANDPICK_CAMERA_PROGRAM), camera_args);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("handpick-camera-recording-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto mcap = dir / "camera.mcap";
  std::vector<std::string> record_args = {"record", mcap.string(), "--duration",
                                          "5",      "--log-level", "warn"};
  record_args.insert(record_args.end(), dds_args.begin(), dds_args.end());
  const auto recorded =
      testing::RunProcess(testing::BuiltProgram(HANDPICK_MONITOR_PROGRAM), record_args, 60s);
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;

  const auto video = VideoFrom(mcap, "/cam1/video");
  ASSERT_GE(video.size(), 60u) << "about 4 s at 30 fps after the first key frame";
  const auto stream = dir / "camera.h264";
  {
    std::ofstream out(stream, std::ios::binary);
    for (const VideoMessage& frame : video) out << frame.data;
  }
  const auto probe = testing::RunProcess(
      kFfprobe,
      {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
       "stream=nb_read_frames,width,height,codec_name", "-of", "csv=p=0", stream.string()},
      60s);
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  EXPECT_EQ(probe.out, "h264,640,480," + std::to_string(video.size()) + "\n");

  const auto decoded = testing::RunProcess(
      kFfmpeg, {"-v", "error", "-i", stream.string(), "-f", "rawvideo", "-pix_fmt", "gray", "-"},
      120s);
  ASSERT_EQ(decoded.exit_code, 0) << decoded.err;
  const std::size_t picture = static_cast<std::size_t>(kWidth) * kHeight;
  ASSERT_EQ(decoded.out.size(), picture * video.size()) << "one picture per message";
  std::optional<std::uint32_t> previous;
  for (std::size_t i = 0; i < video.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const auto* luma = reinterpret_cast<const std::uint8_t*>(decoded.out.data() + i * picture);
    const auto stamp = ReadStamp(luma, kWidth, kWidth, kHeight);
    ASSERT_TRUE(stamp.has_value()) << "no readable stamp in the decoded picture";
    EXPECT_EQ(stamp->capture_time_us, video[i].timestamp_us) << "pixels and message agree";
    if (previous) {
      EXPECT_EQ(stamp->counter, *previous + 1) << "no frame lost or repeated";
    }
    previous = stamp->counter;
  }
  ExpectReplayedAsCameraFrames(mcap);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace handpick::camera
