// handpick-hand run as a program on a real recording, the scripted operator and a missing
// file: every line is JSON, the summary counts what the lines show, and the exit codes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

struct ToolRun {
  int exit_code = -1;
  std::vector<std::string> lines;  // stdout and stderr, line by line
};

std::string Env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

ToolRun RunTool(const std::string& arguments) {
  const std::string tool = Env("HANDPICK_BINARY_DIR") + "/operator_station/tools/handpick-hand";
  ToolRun run;
  FILE* pipe = popen((tool + " " + arguments + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return run;
  std::string line;
  for (int c; (c = std::fgetc(pipe)) != EOF;) {
    if (c != '\n') {
      line += static_cast<char>(c);
      continue;
    }
    run.lines.push_back(line);
    line.clear();
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::filesystem::path Recording(const std::string& name) {
  return std::filesystem::path(Env("HANDPICK_SOURCE_DIR")) / ".." / "shared" / "data" / "leap" /
         (name + ".ndjson.gz");
}

// Parses every line; checks the frame lines against the summary (the last line).
void ExpectConsistent(const ToolRun& run, const std::string& file) {
  ASSERT_GE(run.lines.size(), 2u);
  std::uint64_t frames = 0, hand_frames = 0, taps = 0, double_taps = 0;
  for (std::size_t i = 0; i + 1 < run.lines.size(); ++i) {
    const auto line = nlohmann::json::parse(run.lines[i]);  // throws (fails) if not JSON
    ++frames;
    ASSERT_TRUE(line.contains("t_us") && line.contains("target") && line.contains("clamped"));
    if (line["hand"].get<bool>()) {
      ++hand_frames;
      EXPECT_EQ(line["palm"].size(), 3u);
      EXPECT_EQ(line["target"].size(), 3u);
    } else {
      EXPECT_TRUE(line["palm"].is_null());
    }
    for (const auto& event : line["events"]) {
      taps += event == "tap";
      double_taps += event == "double tap";
    }
  }
  const auto summary = nlohmann::json::parse(run.lines.back());
  EXPECT_TRUE(summary["summary"].get<bool>());
  EXPECT_EQ(summary["file"], file);
  EXPECT_EQ(summary["frames"], frames);
  EXPECT_EQ(summary["hand_frames"], hand_frames);
  EXPECT_EQ(summary["taps"], taps);
  EXPECT_EQ(summary["double_taps"], double_taps);
  EXPECT_EQ(summary["skipped"], 0u);
  EXPECT_EQ(summary["errors"], 0u);
}

TEST(HandpickHandToolTest, RealRecordingLinesMatchTheSummary) {
  const auto file = Recording("confidence-37fps");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared recordings at " << file;
  const ToolRun run = RunTool(file.string());
  EXPECT_EQ(run.exit_code, 0);
  ExpectConsistent(run, file.string());
  // 530: the count in the recordings' README (../shared/data/leap/README.md).
  EXPECT_EQ(nlohmann::json::parse(run.lines.back())["frames"], 530);
}

TEST(HandpickHandToolTest, ScriptedOperatorDoubleTapsEveryFruit) {
  const ToolRun run = RunTool("--source scripted --fruits 3 --seed 4");
  EXPECT_EQ(run.exit_code, 0);
  ExpectConsistent(run, "scripted");
  EXPECT_EQ(nlohmann::json::parse(run.lines.back())["double_taps"], 3);
}

// A missing file is a usage error (exit 2), as in operator_station.
TEST(HandpickHandToolTest, MissingFileIsAUsageErrorNamingIt) {
  const ToolRun run = RunTool("/nonexistent/recording.ndjson.gz --summary-only");
  EXPECT_EQ(run.exit_code, 2);
  ASSERT_FALSE(run.lines.empty());
  EXPECT_NE(run.lines.front().find("does not exist: /nonexistent/recording.ndjson.gz"),
            std::string::npos)
      << run.lines.front();
}

TEST(HandpickHandToolTest, SummaryOnlyPrintsOneLinePerFile) {
  const auto a = Recording("wave"), b = Recording("gun");
  if (!std::filesystem::exists(a)) GTEST_SKIP() << "no shared recordings at " << a;
  const ToolRun run = RunTool("--summary-only " + a.string() + " " + b.string());
  EXPECT_EQ(run.exit_code, 0);
  ASSERT_EQ(run.lines.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(run.lines[0])["frames"], 111);
  EXPECT_EQ(nlohmann::json::parse(run.lines[1])["frames"], 134);
}

}  // namespace
