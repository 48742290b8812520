// Recording and replay as real processes on loopback DDS: robot_server (+ a scripted
// operator_station) recorded by `handpick-monitor record`, the file checked by @mcap/core
// (tests/js/mcap_validate.mjs); a SIGKILLed recorder's file; replay observed by echo.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "shared/mcap/mcap_reader.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/js_checks.h"
#include "tests/support/system_launch.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;
using nlohmann::json;

constexpr auto kProcessLimit = 90s;

std::string McapPath(const std::string& name) {
  return (TestDirectory() / (name + ".mcap")).string();
}

// Runs the validator; returns its JSON report (empty object when it printed none).
json Validate(const std::string& path, std::vector<std::string> extra, int* exit_code) {
  const char* source_dir = std::getenv("HANDPICK_SOURCE_DIR");
  std::vector<std::string> args = {"node", std::string(source_dir) + "/tests/js/mcap_validate.mjs",
                                   path};
  args.insert(args.end(), extra.begin(), extra.end());
  ChildProcess node("/usr/bin/env", args);
  const auto line = node.ReadLine(kProcessLimit);
  *exit_code = node.WaitForExit(kProcessLimit).value_or(-1);
  return line ? json::parse(*line, nullptr, false) : json::object();
}

std::uint64_t CountWithOurReader(const std::string& path, mcap::ReadEnd* end) {
  mcap::McapReader reader = mcap::McapReader::FromFile(path);
  std::uint64_t messages = 0;
  while (reader.Next()) ++messages;
  *end = reader.end();
  return messages;
}

// The tests that check the files with @mcap/core under Node.js.
class McapValidatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const auto reason = handpick::testing::JsChecksUnavailable("@mcap/core")) {
      GTEST_SKIP() << *reason;
    }
  }
};

TEST_F(McapValidatorTest, ARecordedSessionPassesTheMcapCoreValidator) {
  const std::uint32_t domain = TestDomain(0);
  const std::string path = McapPath("session");
  auto robot = StartRobot(domain, "arm1", {"--config", QuickRobotConfigFile().string()});
  auto recorder = StartMonitor(
      domain, {"record", path, "--duration", "10", "--compression", "zstd", "--log-level", "warn"});
  auto station =
      StartStation(domain, "arm1", {"--fruits", "1", "--auto-start", "--json", "--duration", "7"});
  EXPECT_EQ(recorder->WaitForExit(kProcessLimit), 0) << "the recorder did not finish cleanly";
  Stop(*station, 10s);
  Stop(*robot, 10s);

  int exit_code = -1;
  const json report =
      Validate(path, {"--expect-channels", "joint_state,robot_status,target_pose,hand_frame,tf"},
               &exit_code);
  EXPECT_EQ(exit_code, 0) << report.dump();
  ASSERT_TRUE(report.contains("indexed_messages")) << report.dump();
  EXPECT_GT(report["indexed_messages"].get<int>(), 200) << report.dump();
  EXPECT_TRUE(report["data_crc_checked"].get<bool>());
  EXPECT_TRUE(report["summary_crc_checked"].get<bool>());
  EXPECT_GT(report["chunks"].get<int>(), 3) << "chunks close at least every second";
  const auto& schemas = report["schemas"];
  EXPECT_NE(std::find(schemas.begin(), schemas.end(), "foxglove.FrameTransforms"), schemas.end());
  EXPECT_NE(std::find(schemas.begin(), schemas.end(), "handpick.telemetry.JointState"),
            schemas.end());
  mcap::ReadEnd end;
  EXPECT_EQ(CountWithOurReader(path, &end), report["indexed_messages"].get<std::uint64_t>());
  EXPECT_EQ(end, mcap::ReadEnd::kComplete);
}

TEST_F(McapValidatorTest, AKilledRecorderLeavesEveryCompleteMessageReadable) {
  const std::uint32_t domain = TestDomain(1);
  const std::string path = McapPath("killed");
  auto robot = StartRobot(domain, "arm1", {"--config", QuickRobotConfigFile().string()});
  auto recorder = StartMonitor(domain, {"record", path, "--log-level", "warn"});
  // Wait until chunks reached the file (they close every second), then kill mid-recording.
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline &&
         (!std::filesystem::exists(path) || std::filesystem::file_size(path) < 20'000)) {
    std::this_thread::sleep_for(200ms);
  }
  std::this_thread::sleep_for(700ms);  // most likely in the middle of the next chunk
  recorder->Signal(SIGKILL);
  recorder->WaitForExit(10s);
  Stop(*robot, 10s);

  mcap::ReadEnd end;
  const std::uint64_t ours = CountWithOurReader(path, &end);
  EXPECT_EQ(end, mcap::ReadEnd::kTruncated);
  int exit_code = -1;
  const json report = Validate(path, {"--truncated"}, &exit_code);
  EXPECT_EQ(exit_code, 0) << report.dump();
  ASSERT_TRUE(report.contains("stream_messages")) << report.dump();
  EXPECT_FALSE(report["stream_done"].get<bool>());
  EXPECT_GT(report["stream_messages"].get<std::uint64_t>(), 50u);
  EXPECT_EQ(report["stream_messages"].get<std::uint64_t>(), ours);
}

TEST(McapSystemTest, ReplayRepublishesTheRecordedTelemetry) {
  const std::uint32_t record_domain = TestDomain(2);
  const std::uint32_t replay_domain = TestDomain(3);
  const std::string path = McapPath("replay");
  {
    auto robot = StartRobot(record_domain, "arm7", {"--config", QuickRobotConfigFile().string()});
    auto recorder = StartMonitor(record_domain, {"record", path, "--duration", "5", "--compression",
                                                 "lz4", "--log-level", "warn"});
    ASSERT_EQ(recorder->WaitForExit(kProcessLimit), 0);
    Stop(*robot, 10s);
  }
  // Nobody on the replay domain but the replayer: what echo sees comes from the file.
  auto echo = StartMonitor(replay_domain, {"echo", "joint_state", "--json", "--count", "5"});
  std::this_thread::sleep_for(1s);
  auto replay = StartMonitor(replay_domain, {"replay", path, "--loop", "--log-level", "warn"});
  int seen = 0;
  while (const auto line = ReadJsonLine(*echo, 30s)) {
    EXPECT_EQ((*line)["robot_id"], "arm7") << line->dump();
    EXPECT_EQ((*line)["joints"].size(), 4u) << line->dump();
    if (++seen == 5) break;
  }
  EXPECT_EQ(seen, 5) << "echo saw no replayed joint states";
  EXPECT_EQ(Stop(*replay, 10s), 0);
}

}  // namespace
}  // namespace handpick::system_testing
