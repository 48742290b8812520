// Damaged recordings made in a temp dir: garbled lines are counted skips naming file and
// line, a truncated or corrupt gzip stops with a clear error after the good frames, never a
// crash; plain .ndjson and a disappearing hand are handled.
#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <sstream>

#include "operator_station/sources/recording_source.h"
#include "tests/operator_station/sources/leap_test_data.h"

namespace handpick::sources {
namespace {

constexpr auto kWait = std::chrono::seconds(1);

// Every line of a gzip (or plain) file.
std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  std::string text;
  char buffer[1 << 16];
  int n;
  while ((n = gzread(file, buffer, sizeof(buffer))) > 0)
    text.append(buffer, static_cast<std::size_t>(n));
  gzclose(file);
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

void WriteText(const std::filesystem::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& line : lines) out << line << '\n';
}

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Outcome {
  int frames = 0;
  int no_hand_frames = 0;
  SourceStatus last = SourceStatus::kFrame;
  SourceHealth health;
};

Outcome Drain(const std::filesystem::path& path) {
  RecordingSource source(RecordingSourceOptions{path, HandPreference::kPreferRight, false, false});
  Outcome outcome;
  hand::HandFrame frame;
  while ((outcome.last = source.Next(&frame, kWait)) == SourceStatus::kFrame) {
    ++outcome.frames;
    outcome.no_hand_frames += frame.hand ? 0 : 1;
  }
  outcome.health = source.Health();
  return outcome;
}

class RecordingRobustnessTest : public ::testing::Test {
 protected:
  testing::TempDir dir_;
};

TEST_F(RecordingRobustnessTest, PlainNdjsonCopyReplaysLikeTheGzipOriginal) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  const auto plain = dir_.path() / "wave.ndjson";
  WriteText(plain, ReadLines(wave));
  const Outcome outcome = Drain(plain);
  EXPECT_EQ(outcome.frames, 111);
  EXPECT_EQ(outcome.last, SourceStatus::kEnd);
  EXPECT_EQ(outcome.health.errors, 0u);
}

TEST_F(RecordingRobustnessTest, GarbledLinesAreCountedSkipsNamingFileAndLine) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  std::vector<std::string> lines = ReadLines(wave);
  lines.resize(11);  // header + 10 good frames
  std::string missing_field = lines[10];
  missing_field.replace(missing_field.find("\"palmPosition\""), 14, "\"palmPositionX\"");
  std::string bad_number = lines[10];
  bad_number.replace(bad_number.find("\"grabStrength\":"), 15, "\"grabStrength\":null,\"x\":");
  const std::string earlier = lines[3];                 // timestamp older than the frames before it
  lines.insert(lines.begin() + 3, "this is not json");  // line 4
  lines.insert(lines.begin() + 5, lines[4].substr(0, lines[4].size() / 2));  // truncated line 6
  lines.push_back(earlier);
  lines.push_back(missing_field);
  lines.push_back(bad_number);
  lines.push_back("{\"id\":5,\"hands\":[],\"pointables\":[]}");  // no timestamp
  lines.push_back("");
  const auto path = dir_.path() / "garbled.ndjson";
  WriteText(path, lines);
  const Outcome outcome = Drain(path);
  EXPECT_EQ(outcome.last, SourceStatus::kEnd);
  EXPECT_EQ(outcome.frames, 10);
  EXPECT_EQ(outcome.health.frames_skipped, 7u);
  EXPECT_EQ(outcome.health.errors, 7u);
  EXPECT_NE(
      outcome.health.last_error.find(path.string() + ":" + std::to_string(lines.size()) + ":"),
      std::string::npos)
      << outcome.health.last_error;
}

TEST_F(RecordingRobustnessTest, EachKindOfDamageExplainsItself) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  const std::vector<std::string> lines = ReadLines(wave);
  std::string missing = lines[2];
  missing.replace(missing.find("\"palmPosition\""), 14, "\"palmPositionX\"");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"id\": 1, \"timestamp\": 2, \"hands\": [", "not a JSON object"},
      {missing, "palmPosition"},
      {"{\"id\":1,\"timestamp\":2,\"hands\":[],\"pointables\":[],\"gestures\":{}}", "gestures"}};
  for (const auto& [line, expected] : cases) {
    const auto path = dir_.path() / "one.ndjson";
    WriteText(path, {lines[0], line});
    const Outcome outcome = Drain(path);
    EXPECT_EQ(outcome.health.frames_skipped, 1u) << line.substr(0, 60);
    EXPECT_NE(outcome.health.last_error.find(expected), std::string::npos)
        << outcome.health.last_error;
    EXPECT_NE(outcome.health.last_error.find("one.ndjson:2:"), std::string::npos);
  }
}

TEST_F(RecordingRobustnessTest, HandThatDisappearsGivesExplicitNoHandFrames) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  std::vector<std::string> lines = ReadLines(wave);
  lines.resize(6);
  for (int i = 3; i <= 4; ++i) {  // frames 3 and 4: the service lost the hand
    std::string& l = lines[static_cast<std::size_t>(i)];
    const auto hands = l.find("\"hands\":[");
    const auto end = l.find("],\"id\"", hands);
    ASSERT_NE(end, std::string::npos);
    l.replace(hands, end + 1 - hands, "\"hands\":[]");
  }
  const auto path = dir_.path() / "lost.ndjson";
  WriteText(path, lines);
  const Outcome outcome = Drain(path);
  EXPECT_EQ(outcome.frames, 5);
  EXPECT_EQ(outcome.no_hand_frames, 2);
  EXPECT_EQ(outcome.health.errors, 0u) << outcome.health.last_error;
}

TEST_F(RecordingRobustnessTest, TruncatedGzipDeliversTheGoodFramesThenAClearError) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  const std::string bytes = ReadBytes(wave);
  const auto path = dir_.path() / "cut.ndjson.gz";
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() * 6 / 10);
  const Outcome outcome = Drain(path);
  EXPECT_EQ(outcome.last, SourceStatus::kError);
  EXPECT_GT(outcome.frames, 20);
  EXPECT_LT(outcome.frames, 111);
  EXPECT_EQ(outcome.health.state, SourceState::kFailed);
  EXPECT_NE(outcome.health.last_error.find("truncated"), std::string::npos)
      << outcome.health.last_error;
  EXPECT_NE(outcome.health.last_error.find("cut.ndjson.gz"), std::string::npos);
}

TEST_F(RecordingRobustnessTest, CorruptGzipStopsWithAnErrorWithoutCrashing) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  std::string bytes = ReadBytes(wave);
  for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 64; ++i)
    bytes[i] = static_cast<char>(bytes[i] ^ 0x5A);
  const auto path = dir_.path() / "corrupt.ndjson.gz";
  std::ofstream(path, std::ios::binary) << bytes;
  const Outcome outcome = Drain(path);
  EXPECT_EQ(outcome.last, SourceStatus::kError);
  EXPECT_LT(outcome.frames, 111);
  EXPECT_NE(outcome.health.last_error.find("corrupt.ndjson.gz"), std::string::npos);
}

TEST_F(RecordingRobustnessTest, UnsupportedProtocolVersionIsAnError) {
  const auto path = dir_.path() / "v9.ndjson";
  WriteText(path, {"{\"version\":9}", "{\"id\":1,\"timestamp\":2,\"hands\":[],\"pointables\":[]}"});
  const Outcome outcome = Drain(path);
  EXPECT_EQ(outcome.last, SourceStatus::kError);
  EXPECT_EQ(outcome.frames, 0);
  EXPECT_NE(outcome.health.last_error.find("version 6"), std::string::npos);
}

TEST_F(RecordingRobustnessTest, MissingFileThrowsNamingItAndTheFix) {
  const auto path = dir_.path() / "absent.ndjson.gz";
  try {
    RecordingSource source(RecordingSourceOptions{path});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("hand.source.source"), std::string::npos);
  }
}

}  // namespace
}  // namespace handpick::sources
