// The tap injector of the real-hand tap evaluation, on a synthetic recording: deterministic per
// seed, only the index fingertip moves and only along the palm normal, by the model's depth and
// timing, inside hand tracks and spaced apart.
#include "operator_station/tools/tap_injection.h"

#include <gtest/gtest.h>

#include <cmath>

namespace handpick::tools {
namespace {

constexpr std::int64_t kPeriodUs = 10'000;

// 8 s at 100 fps of a still, tilted hand (palm normal not along an axis), with a hand loss
// from 3.0 to 3.5 s.
CapturedStream StillTiltedHand() {
  CapturedStream stream;
  for (std::int64_t t_us = 0; t_us < 8'000'000; t_us += kPeriodUs) {
    hand::HandFrame frame;
    frame.timestamp_us = t_us;
    if (t_us < 3'000'000 || t_us >= 3'500'000) {
      hand::HandState hand;
      hand.id = t_us < 3'000'000 ? 1 : 2;
      hand.palm_position_mm = Eigen::Vector3d(10, 200, 20);
      hand.palm_normal = Eigen::Vector3d(0.3, -0.9, 0.1).normalized() * 1.01;
      for (auto& finger : hand.fingers) finger.tip_position_mm = Eigen::Vector3d(10, 200, -60);
      frame.hand = hand;
    }
    stream.frames.push_back(frame);
  }
  return stream;
}

TapInjection Injection(double depth_mm, double duration_ms, std::uint64_t seed) {
  TapInjection injection;
  injection.depth_mm = depth_mm;
  injection.tap_duration_ms = duration_ms;
  injection.seed = seed;
  return injection;
}

TEST(TapInjectionTest, DipIsSmoothAndReachesItsDepthHalfway) {
  EXPECT_EQ(TapDipMm(0, 20, 170), 0);
  EXPECT_EQ(TapDipMm(170, 20, 170), 0);
  EXPECT_EQ(TapDipMm(-5, 20, 170), 0);
  EXPECT_NEAR(TapDipMm(85, 20, 170), 20, 1e-9);
  EXPECT_NEAR(TapDipMm(1, 20, 170), 0, 0.01);  // starts with zero slope (sin²)
}

TEST(TapInjectionTest, MovesOnlyTheIndexTipAlongThePalmNormalByTheModel) {
  const CapturedStream stream = StillTiltedHand();
  const InjectedCopy copy = InjectDoubleTaps(stream, Injection(22, 150, 1));
  ASSERT_EQ(copy.labels.size(), 3u);
  double deepest_mm = 0;
  for (std::size_t i = 0; i < stream.frames.size(); ++i) {
    ASSERT_EQ(copy.frames[i].hand.has_value(), stream.frames[i].hand.has_value());
    if (!stream.frames[i].hand) continue;
    const hand::HandState& before = *stream.frames[i].hand;
    const hand::HandState& after = *copy.frames[i].hand;
    EXPECT_EQ(after.palm_position_mm, before.palm_position_mm);
    for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
      if (f == static_cast<std::size_t>(hand::Finger::kIndex)) continue;
      EXPECT_EQ(after.fingers[f].tip_position_mm, before.fingers[f].tip_position_mm);
    }
    const Eigen::Vector3d moved =
        after.fingers[1].tip_position_mm - before.fingers[1].tip_position_mm;
    const Eigen::Vector3d normal = before.palm_normal.normalized();
    EXPECT_NEAR((moved - moved.dot(normal) * normal).norm(), 0, 1e-9) << "along the normal";
    EXPECT_GE(moved.dot(normal), -1e-9) << "toward the palm's side";
    deepest_mm = std::max(deepest_mm, moved.dot(normal));
  }
  EXPECT_NEAR(deepest_mm, 22, 0.1);
}

TEST(TapInjectionTest, DoubleTapsAreTimedByTheModelInsideTracksAndSpaced) {
  const CapturedStream stream = StillTiltedHand();
  TapInjection injection = Injection(20, 200, 7);
  const InjectedCopy copy = InjectDoubleTaps(stream, injection);
  ASSERT_EQ(copy.labels.size(), 3u);
  for (std::size_t i = 0; i < copy.labels.size(); ++i) {
    const sources::ScriptedEvent& label = copy.labels[i];
    EXPECT_EQ(label.kind, sources::ScriptedEventKind::kDoubleTap);
    // Onset to onset 250-340 ms, plus the second tap's 200 ms.
    EXPECT_GE(label.end_us - label.start_us, 450'000);
    EXPECT_LE(label.end_us - label.start_us, 540'000);
    EXPECT_FALSE(label.start_us < 3'500'000 && label.end_us >= 3'000'000) << "across the loss";
    EXPECT_GE(label.start_us, 250'000) << "after the hand has settled";
    if (i > 0) {
      EXPECT_GE(label.start_us - copy.labels[i - 1].end_us, 1'300'000);
    }
  }
  const InjectedCopy again = InjectDoubleTaps(stream, injection);
  ASSERT_EQ(again.labels.size(), copy.labels.size());
  for (std::size_t i = 0; i < copy.labels.size(); ++i) {
    EXPECT_EQ(again.labels[i].start_us, copy.labels[i].start_us) << "deterministic per seed";
  }
  injection.seed = 8;
  EXPECT_NE(InjectDoubleTaps(stream, injection).labels[0].start_us, copy.labels[0].start_us);
}

TEST(TapInjectionTest, NoRoomMeansNoDoubleTap) {
  CapturedStream stream = StillTiltedHand();
  stream.frames.resize(60);  // 0.6 s: settling + a double tap + the tail do not fit
  EXPECT_TRUE(InjectDoubleTaps(stream, TapInjection{}).labels.empty());
}

}  // namespace
}  // namespace handpick::tools
