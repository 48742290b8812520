// The camera live in Foxglove: handpick-camera (test source) and handpick-monitor foxglove over
// real DDS on loopback, checked by node tests/js/foxglove_check.mjs with the official
// @foxglove/ws-protocol client: the "/<robot>/video" channel (foxglove.CompressedVideo) and
// the camera status are advertised, decode, and the video frames are h264 with data and
// increasing capture timestamps.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/built_program.h"
#include "tests/support/child_process.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/js_checks.h"

namespace handpick::camera {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;

std::vector<std::string> WithDds(std::vector<std::string> args, std::uint32_t domain) {
  const auto dds_args = testing::LoopbackArgs(domain);
  args.insert(args.end(), dds_args.begin(), dds_args.end());
  return args;
}

TEST(CameraFoxglove, TheOfficialClientDecodesTheVideoChannel) {
  if (std::string(HANDPICK_NODE_PROGRAM).empty()) {
    GTEST_SKIP() << "node was not found at configure time; install nodejs (Debian 12: 18)";
  }
  if (const auto reason = testing::JsChecksUnavailable("@foxglove/ws-protocol")) {
    GTEST_SKIP() << *reason;
  }
  const std::uint32_t domain = testing::TestDomain(0);
  ChildProcess camera(testing::BuiltProgram(HANDPICK_CAMERA_PROGRAM),
                      WithDds({"--test-source", "--robot-id", "fox-cam"}, domain));
  ChildProcess monitor(testing::BuiltProgram(HANDPICK_MONITOR_PROGRAM),
                       WithDds({"foxglove", "--port", "0", "--status-interval", "1"}, domain));
  const auto line = monitor.ReadLine(30s);
  const std::string announced = "foxglove: ";
  ASSERT_TRUE(line && line->rfind(announced + "ws://127.0.0.1:", 0) == 0)
      << "no ws:// URL from the monitor";
  const std::optional<std::string> url = line->substr(announced.size());
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  const auto script = std::filesystem::path(source ? source : ".") / "tests/js/foxglove_check.mjs";
  ChildProcess node(HANDPICK_NODE_PROGRAM,
                    {script.string(), "--url", *url, "--robot", "fox-cam", "--topics",
                     "video,camera_status", "--seconds", "40", "--no-robot"});
  std::optional<nlohmann::json> summary;
  while (const auto line = node.ReadLine(90s)) {
    if (!line->empty() && line->front() == '{')
      summary = nlohmann::json::parse(*line, nullptr, false);
  }
  ASSERT_TRUE(summary) << "the check printed no summary";
  EXPECT_EQ(node.WaitForExit(10s), 0) << summary->dump();
  EXPECT_TRUE(summary->value("ok", false)) << summary->dump();
  EXPECT_GE(summary->value("video_frames", 0), 3) << summary->dump();
  monitor.Signal(SIGTERM);
  camera.Signal(SIGTERM);
  EXPECT_EQ(camera.WaitForExit(10s), 0);
}

}  // namespace
}  // namespace handpick::camera
