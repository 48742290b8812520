// Replay of the shared real Leap recordings: every file parses cleanly with the frame counts of
// their README (../shared/data/leap/README.md), fields convert with the right units and hand
// choice, the service's own gestures come through, and pacing and looping behave.
#include "operator_station/sources/recording_source.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/operator_station/sources/leap_test_data.h"

namespace handpick::sources {
namespace {

using testing::LeapRecordingFacts;

constexpr auto kWait = std::chrono::seconds(1);

RecordingSource Open(const std::filesystem::path& path, bool realtime = false, bool loop = false,
                     HandPreference preference = HandPreference::kPreferRight) {
  return RecordingSource(RecordingSourceOptions{path, preference, realtime, loop});
}

// The second line (first frame) of a gzip recording, parsed.
nlohmann::json FirstFrameJson(const std::filesystem::path& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  std::string text;
  char buffer[1 << 16];
  int lines = 0;
  while (lines < 2) {
    const int n = gzread(file, buffer, sizeof(buffer));
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  }
  gzclose(file);
  const auto first = text.find('\n');
  return nlohmann::json::parse(text.substr(first + 1, text.find('\n', first + 1) - first - 1));
}

class AllRecordingsTest : public ::testing::TestWithParam<LeapRecordingFacts> {};

TEST_P(AllRecordingsTest, ParsesWithoutErrorsAndHasTheReadmeFrameCount) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, GetParam().name);
  RecordingSource source = Open(path);
  hand::HandFrame frame;
  int frames = 0;
  std::int64_t previous_timestamp = -1;
  std::map<std::int32_t, std::int64_t> last_visible_by_hand;
  SourceStatus status;
  while ((status = source.Next(&frame, kWait)) == SourceStatus::kFrame) {
    ++frames;
    EXPECT_GT(frame.timestamp_us, previous_timestamp);
    previous_timestamp = frame.timestamp_us;
    ASSERT_TRUE(frame.hand.has_value()) << "frame " << frame.frame_id;
    EXPECT_LT(frame.hand->palm_position_mm.norm(), 1000.0);
    EXPECT_NEAR(frame.hand->palm_normal.norm(), 1.0, 0.01);
    // timeVisible (seconds in the JSON) grows with the frames, never jumping to the clock.
    auto [it, first] =
        last_visible_by_hand.try_emplace(frame.hand->id, frame.hand->visible_time_us);
    if (!first) {
      EXPECT_GE(frame.hand->visible_time_us, it->second) << "frame " << frame.frame_id;
    }
    EXPECT_LT(frame.hand->visible_time_us, 600'000'000) << "frame " << frame.frame_id;
    it->second = frame.hand->visible_time_us;
  }
  EXPECT_EQ(status, SourceStatus::kEnd);
  EXPECT_EQ(frames, GetParam().frames);
  const SourceHealth health = source.Health();
  EXPECT_EQ(health.frames_skipped, 0u) << health.last_error;
  EXPECT_EQ(health.errors, 0u) << health.last_error;
  EXPECT_EQ(health.frames_delivered, static_cast<std::uint64_t>(frames));
  EXPECT_EQ(health.state, SourceState::kEnded);
}

INSTANTIATE_TEST_SUITE_P(SharedData, AllRecordingsTest,
                         ::testing::ValuesIn(testing::LeapRecordings()), [](const auto& info) {
                           std::string name = info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Distinct gesture ids per type over a whole recording.
std::map<LeapGestureType, std::set<std::int32_t>> ServiceGestureIds(
    const std::filesystem::path& path) {
  RecordingSource source = Open(path);
  std::map<LeapGestureType, std::set<std::int32_t>> ids;
  hand::HandFrame frame;
  while (source.Next(&frame, kWait) == SourceStatus::kFrame) {
    const LeapServiceGestures& gestures = source.service_gestures();
    EXPECT_EQ(gestures.frame_id, frame.frame_id);
    for (std::size_t i = 0; i < gestures.count; ++i)
      ids[gestures.items[i].type].insert(gestures.items[i].id);
  }
  return ids;
}

TEST(RecordingSourceTest, ThreeClapsHasOneServiceKeyTapAndTwoCircles) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "three-claps");
  auto ids = ServiceGestureIds(path);
  EXPECT_EQ(ids[LeapGestureType::kKeyTap].size(), 1u);
  EXPECT_EQ(ids[LeapGestureType::kCircle].size(), 2u);
  EXPECT_EQ(ids[LeapGestureType::kSwipe].size(), 0u);
}

TEST(RecordingSourceTest, WaveHasFiveServiceKeyTapsAndEightSwipes) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "wave");
  auto ids = ServiceGestureIds(path);
  EXPECT_EQ(ids[LeapGestureType::kKeyTap].size(), 5u);
  EXPECT_EQ(ids[LeapGestureType::kSwipe].size(), 8u);
}

TEST(RecordingSourceTest, KeyTapReportCarriesPositionDurationAndFinger) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "three-claps");
  RecordingSource source = Open(path);
  hand::HandFrame frame;
  while (source.Next(&frame, kWait) == SourceStatus::kFrame) {
    const LeapServiceGestures& g = source.service_gestures();
    for (std::size_t i = 0; i < g.count; ++i) {
      if (g.items[i].type != LeapGestureType::kKeyTap) continue;
      EXPECT_EQ(frame.frame_id, 156382);
      EXPECT_EQ(g.items[i].state, LeapGestureState::kStop);
      EXPECT_EQ(g.items[i].hand_id, 23);
      EXPECT_EQ(g.items[i].pointable_id, 230);
      EXPECT_EQ(g.items[i].duration_us, 108494);
      EXPECT_NEAR(g.items[i].position_mm.y(), 264.146, 1e-9);
      return;
    }
  }
  FAIL() << "no keyTap found";
}

TEST(RecordingSourceTest, FieldsAndFingersMatchTheJsonOfThePreferredHand) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "three-claps");
  const nlohmann::json json = FirstFrameJson(path);
  RecordingSource source = Open(path);
  hand::HandFrame frame;
  ASSERT_EQ(source.Next(&frame, kWait), SourceStatus::kFrame);
  EXPECT_EQ(frame.frame_id, json["id"].get<std::int64_t>());
  EXPECT_EQ(frame.timestamp_us, json["timestamp"].get<std::int64_t>());
  ASSERT_TRUE(frame.hand);
  const auto& right = json["hands"][1];
  ASSERT_EQ(right["type"], "right");
  EXPECT_EQ(frame.hand->id, right["id"].get<int>());
  EXPECT_EQ(frame.hand->side, hand::HandSide::kRight);
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(frame.hand->palm_position_mm[a], right["palmPosition"][a].get<double>());
    EXPECT_DOUBLE_EQ(frame.hand->palm_velocity_mm_s[a], right["palmVelocity"][a].get<double>());
    EXPECT_DOUBLE_EQ(frame.hand->direction[a], right["direction"][a].get<double>());
  }
  EXPECT_DOUBLE_EQ(frame.hand->confidence, right["confidence"].get<double>());
  int fingers_checked = 0;
  for (const auto& p : json["pointables"]) {
    if (p["handId"] != right["id"]) continue;
    const auto& finger = frame.hand->fingers[p["type"].get<std::size_t>()];
    EXPECT_DOUBLE_EQ(finger.tip_position_mm.y(), p["tipPosition"][1].get<double>());
    EXPECT_DOUBLE_EQ(finger.tip_velocity_mm_s.x(), p["tipVelocity"][0].get<double>());
    EXPECT_EQ(finger.extended, p["extended"].get<bool>());
    ++fingers_checked;
  }
  EXPECT_EQ(fingers_checked, 5);
}

TEST(RecordingSourceTest, HandPreferenceChoosesLeftRightOrFirst) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "three-claps");  // left id 23 listed first, right id 10
  hand::HandFrame frame;
  for (const auto& [preference, id] :
       {std::pair{HandPreference::kPreferRight, 10}, std::pair{HandPreference::kPreferLeft, 23},
        std::pair{HandPreference::kFirst, 23}}) {
    RecordingSource source = Open(path, false, false, preference);
    ASSERT_EQ(source.Next(&frame, kWait), SourceStatus::kFrame);
    EXPECT_EQ(frame.hand->id, id);
  }
}

TEST(RecordingSourceTest, TimeVisibleIsSecondsInTheJsonAndMicrosecondsInTheFrame) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "brian");  // first frame: timeVisible 1.95995 s
  RecordingSource source = Open(path);
  hand::HandFrame first;
  hand::HandFrame second;
  ASSERT_EQ(source.Next(&first, kWait), SourceStatus::kFrame);
  EXPECT_EQ(first.hand->visible_time_us, 1'959'950);
  // The second frame's JSON carries the service clock (101968 s) instead: it is estimated.
  ASSERT_EQ(source.Next(&second, kWait), SourceStatus::kFrame);
  EXPECT_EQ(second.hand->visible_time_us,
            first.hand->visible_time_us + (second.timestamp_us - first.timestamp_us));
  EXPECT_GE(source.visible_time_repairs(), 1u);
}

TEST(RecordingSourceTest, RealtimeReplayTakesAboutTheRecordedTimeAndFastNeverWaits) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "waiting-short");  // 118 frames over 1.087 s
  for (const bool realtime : {true, false}) {
    RecordingSource source = Open(path, realtime);
    hand::HandFrame frame;
    std::int64_t first_us = -1;
    std::int64_t last_us = 0;
    int no_frame = 0;
    const auto start = std::chrono::steady_clock::now();
    SourceStatus status;
    while ((status = source.Next(&frame, std::chrono::milliseconds(2))) != SourceStatus::kEnd) {
      ASSERT_NE(status, SourceStatus::kError);
      if (status == SourceStatus::kNoFrame) ++no_frame;
      if (status != SourceStatus::kFrame) continue;
      if (first_us < 0) first_us = frame.timestamp_us;
      last_us = frame.timestamp_us;
    }
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double recorded_s = static_cast<double>(last_us - first_us) * 1e-6;
    if (realtime) {
      EXPECT_GE(elapsed_s, 0.95 * recorded_s);
      EXPECT_LT(elapsed_s, 10 * recorded_s);
      EXPECT_GT(no_frame, 0);  // 2 ms timeouts run out between frames ~9 ms apart
    } else {
      // Never waiting for a frame's time is what "fast" means; how fast depends on the build (an
      // -O0 sanitizer build parses this file slower than real time): only a generous bound.
      EXPECT_EQ(no_frame, 0);
      EXPECT_LT(elapsed_s, 10 * recorded_s);
    }
  }
}

TEST(RecordingSourceTest, LoopRestartsWithIncreasingTimestampsAndIds) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "waiting-short");
  RecordingSource source = Open(path, false, true);
  hand::HandFrame frame;
  std::int64_t previous_timestamp = -1;
  std::int64_t previous_id = -1;
  for (int i = 0; i < 3 * 118 + 5; ++i) {
    ASSERT_EQ(source.Next(&frame, kWait), SourceStatus::kFrame) << "frame " << i;
    EXPECT_GT(frame.timestamp_us, previous_timestamp);
    EXPECT_GT(frame.frame_id, previous_id);
    previous_timestamp = frame.timestamp_us;
    previous_id = frame.frame_id;
  }
  EXPECT_EQ(source.Health().frames_skipped, 0u);
}

TEST(RecordingSourceTest, DescribeNamesTheFileAndMode) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "wave");
  EXPECT_EQ(Open(path, true, true).Describe(), "recording " + path.string() + " (realtime, loop)");
}

}  // namespace
}  // namespace handpick::sources
