// Record → replay round trips: frames from the scripted operator and a real recording come
// back from RecordingSource exactly as they were written, gestures included.
#include "operator_station/sources/hand_recorder.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "operator_station/sources/recording_source.h"
#include "operator_station/sources/scripted_operator.h"
#include "tests/operator_station/sources/leap_test_data.h"

namespace handpick::sources {
namespace {

constexpr auto kWait = std::chrono::seconds(1);

void ExpectSameHand(const hand::HandState& a, const hand::HandState& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.side, b.side);
  EXPECT_EQ(a.palm_position_mm, b.palm_position_mm);
  EXPECT_EQ(a.palm_velocity_mm_s, b.palm_velocity_mm_s);
  EXPECT_EQ(a.palm_normal, b.palm_normal);
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_EQ(a.grab_strength, b.grab_strength);
  EXPECT_EQ(a.pinch_strength, b.pinch_strength);
  EXPECT_EQ(a.confidence, b.confidence);
  EXPECT_EQ(a.visible_time_us, b.visible_time_us);
  for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
    EXPECT_EQ(a.fingers[f].tip_position_mm, b.fingers[f].tip_position_mm);
    EXPECT_EQ(a.fingers[f].tip_velocity_mm_s, b.fingers[f].tip_velocity_mm_s);
    EXPECT_EQ(a.fingers[f].extended, b.fingers[f].extended);
  }
}

class HandRecorderTest : public ::testing::Test {
 protected:
  testing::TempDir dir_;
};

TEST_F(HandRecorderTest, ScriptedFramesReplayExactlyIncludingNoHandFrames) {
  ScriptedOperatorOptions options;
  options.realtime = false;
  options.fruit_count = 2;
  options.hand_loss_probability = 1;  // make sure no-hand frames are in the file
  ScriptedOperator op(options);
  std::vector<hand::HandFrame> written;
  const auto path = dir_.path() / "scripted.ndjson.gz";
  {
    HandRecorder recorder(path, "scripted");
    hand::HandFrame frame;
    while (op.Next(&frame, kWait) == SourceStatus::kFrame) {
      ASSERT_TRUE(recorder.Write(frame)) << recorder.error();
      written.push_back(frame);
    }
    ASSERT_TRUE(recorder.Close()) << recorder.error();
  }
  RecordingSource replay(RecordingSourceOptions{path, HandPreference::kPreferRight, false, false});
  hand::HandFrame frame;
  std::size_t i = 0;
  int no_hand = 0;
  for (; replay.Next(&frame, kWait) == SourceStatus::kFrame; ++i) {
    ASSERT_LT(i, written.size());
    EXPECT_EQ(frame.frame_id, written[i].frame_id);
    EXPECT_EQ(frame.timestamp_us, written[i].timestamp_us);
    ASSERT_EQ(frame.hand.has_value(), written[i].hand.has_value()) << "frame " << i;
    if (frame.hand) ExpectSameHand(*frame.hand, *written[i].hand);
    no_hand += frame.hand ? 0 : 1;
  }
  EXPECT_EQ(i, written.size());
  EXPECT_GT(no_hand, 0);
  EXPECT_EQ(replay.Health().errors, 0u) << replay.Health().last_error;
  EXPECT_EQ(replay.visible_time_repairs(), 0u);  // handpick files are trusted as written
}

TEST_F(HandRecorderTest, RealRecordingWithServiceGesturesSurvivesAPlainTextRoundTrip) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  RecordingSource original(
      RecordingSourceOptions{wave, HandPreference::kPreferRight, false, false});
  const auto path = dir_.path() / "wave-copy.ndjson";
  {
    HandRecorder recorder(path, "wave-copy");
    EXPECT_EQ(RecordFrames(original, recorder, 1000, [&] { return &original.service_gestures(); }),
              SourceStatus::kEnd);
    EXPECT_EQ(recorder.frames_written(), 111u);
  }
  RecordingSource first(RecordingSourceOptions{wave, HandPreference::kPreferRight, false, false});
  RecordingSource copy(RecordingSourceOptions{path, HandPreference::kPreferRight, false, false});
  hand::HandFrame a;
  hand::HandFrame b;
  std::set<std::int32_t> key_taps;
  while (first.Next(&a, kWait) == SourceStatus::kFrame) {
    ASSERT_EQ(copy.Next(&b, kWait), SourceStatus::kFrame);
    EXPECT_EQ(a.timestamp_us, b.timestamp_us);
    ExpectSameHand(*a.hand, *b.hand);
    ASSERT_EQ(first.service_gestures().count, copy.service_gestures().count);
    for (std::size_t g = 0; g < copy.service_gestures().count; ++g) {
      const auto& x = first.service_gestures().items[g];
      const auto& y = copy.service_gestures().items[g];
      EXPECT_EQ(x.id, y.id);
      EXPECT_EQ(x.type, y.type);
      EXPECT_EQ(x.state, y.state);
      EXPECT_EQ(x.position_mm, y.position_mm);
      EXPECT_EQ(x.duration_us, y.duration_us);
      if (y.type == LeapGestureType::kKeyTap) key_taps.insert(y.id);
    }
  }
  EXPECT_EQ(copy.Next(&b, kWait), SourceStatus::kEnd);
  EXPECT_EQ(key_taps.size(), 5u);
}

TEST_F(HandRecorderTest, UncreatableFileThrowsNamingIt) {
  const auto path = dir_.path() / "no-such-dir" / "x.ndjson.gz";
  try {
    HandRecorder recorder(path, "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
}

TEST_F(HandRecorderTest, WritingAfterCloseFailsWithAnError) {
  HandRecorder recorder(dir_.path() / "closed.ndjson", "closed");
  ASSERT_TRUE(recorder.Close());
  EXPECT_FALSE(recorder.Write(hand::HandFrame{}));
  EXPECT_NE(recorder.error().find("closed"), std::string::npos);
}

}  // namespace
}  // namespace handpick::sources
