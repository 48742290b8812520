// Tap, double tap and pinch detection on synthetic fingertip traces.
#include "shared/hand/gesture_detector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "tests/shared/hand/synthetic_hand.h"

namespace handpick::hand {
namespace {

using testing::PalmDownHand;
using Vec = Eigen::Vector3d;

constexpr std::int64_t kPeriodUs = 10'000;  // 100 fps

// A recorded gesture event and the frame it came in.
struct Seen {
  GestureType type;
  std::int64_t timestamp_us;
};

class GestureDetectorTest : public ::testing::Test {
 protected:
  // Feeds frames for `duration_ms`, the fingertip dip given by `dip_mm(t since start, ms)` and
  // the palm at `palm(t)`; returns the events seen.
  template <typename Dip, typename Palm>
  void Run(double duration_ms, Dip dip_mm, Palm palm, double pinch = 0) {
    const std::int64_t start_us = now_us_;
    for (; now_us_ - start_us < static_cast<std::int64_t>(duration_ms * 1e3);
         now_us_ += kPeriodUs) {
      const double t_ms = static_cast<double>(now_us_ - start_us) * 1e-3;
      HandState hand = PalmDownHand(palm(t_ms), dip_mm(t_ms));
      hand.pinch_strength = pinch;
      Feed(hand);
    }
  }
  void Still(double duration_ms, double pinch = 0) {
    Run(
        duration_ms, [](double) { return 0.0; }, [](double) { return Vec(0, 200, 0); }, pinch);
  }
  // A 15 mm dip: 60 ms down, 60 ms up (a quick tap), then `rest_ms` still.
  void Tap(double down_ms = 60, double rest_ms = 0) {
    Run(
        2 * down_ms + kPeriodUs * 1e-3,
        [down_ms](double t) { return 15 * (1 - std::abs(t - down_ms) / down_ms); },
        [](double) { return Vec(0, 200, 0); });
    Still(rest_ms);
  }
  // A tap on a finger that curls away as it comes back up (from `from_mm`): up 1.5 mm in
  // 60 ms, then down 23.5 mm in 100 ms: 9.75 mm below the line from its start to its end, but
  // back up by only 15 % of that on the way in (a full tap needs 20 %, a partner 10 %), then
  // `rest_ms` at the new level, 22 mm down.
  void FlattenedTap(double from_mm, double rest_ms) {
    const auto level = [from_mm](double t) {
      if (t < 60) return from_mm + 1.5 * std::sin(std::numbers::pi / 2 * t / 60);
      const double s = std::min((t - 60) / 100, 1.0);
      return from_mm + 1.5 - 23.5 * (1 - std::cos(std::numbers::pi * s)) / 2;
    };
    Run(160 + rest_ms, level, [](double) { return Vec(0, 200, 0); });
  }
  void Feed(const HandState& hand) {
    GestureEvents events;
    detector_.Update(now_us_, hand, &events);
    for (const GestureEvent& e : events) {
      EXPECT_EQ(e.timestamp_us, now_us_) << "events carry their frame's time";
      seen_.push_back({e.type, e.timestamp_us});
    }
  }
  std::vector<GestureType> Types() const {
    std::vector<GestureType> types;
    for (const Seen& s : seen_) types.push_back(s.type);
    return types;
  }

  GestureParams params_;
  GestureDetector detector_{params_};
  std::int64_t now_us_ = 1'000'000;
  std::vector<Seen> seen_;
};

TEST_F(GestureDetectorTest, SingleTapIsATapOnly) {
  Still(300);
  Tap();
  Still(800);
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kTap));
}

TEST_F(GestureDetectorTest, DoubleTapTriggersHarvestInTheFrameTheSecondTapCompletes) {
  Still(300);
  Tap(60, 150);
  // The second tap: its peak at 60 ms, back up at 120 ms.
  const std::int64_t second_start_us = now_us_;
  Tap(60, 300);
  EXPECT_THAT(Types(),
              ::testing::ElementsAre(GestureType::kTap, GestureType::kTap, GestureType::kDoubleTap,
                                     GestureType::kHarvestTrigger));
  ASSERT_EQ(seen_.size(), 4u);
  // Completed on the way back up: after the peak, before the fingertip is fully up.
  EXPECT_GT(seen_[2].timestamp_us, second_start_us + 60'000);
  EXPECT_LE(seen_[2].timestamp_us, second_start_us + 120'000);
  EXPECT_EQ(seen_[1].timestamp_us, seen_[2].timestamp_us);
  EXPECT_EQ(seen_[3].timestamp_us, seen_[2].timestamp_us);
}

TEST_F(GestureDetectorTest, TooSlowSecondTapIsTwoSingleTaps) {
  Still(300);
  Tap(60, params_.max_double_tap_interval_ms + 50);
  Tap();
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kTap, GestureType::kTap));
}

TEST_F(GestureDetectorTest, SlowCurlIsNotATap) {
  Still(300);
  // Pressed at 0.8 × 700 ms, released at 1.67 × 700 ms: 600 ms held, over the 350 ms maximum.
  Tap(2 * params_.max_tap_duration_ms, 300);
  EXPECT_TRUE(seen_.empty());
}

TEST_F(GestureDetectorTest, MovingTheWholeHandIsNotATap) {
  Still(300);
  // The palm (and the fingertip with it) dips 40 mm and comes back, quickly, twice.
  for (int i = 0; i < 2; ++i) {
    Run(
        200, [](double) { return 0.0; },
        [](double t) { return Vec(0, 200 - 40 * std::sin(std::numbers::pi * t / 200), 0); });
  }
  Still(300);
  EXPECT_TRUE(seen_.empty());
}

TEST_F(GestureDetectorTest, TurningTheHandIsNotATap) {
  Still(300);
  // Pitch the whole rigid hand by up to 30° and back: fingertip and normal turn together.
  const std::int64_t start_us = now_us_;
  for (; now_us_ - start_us < 200'000; now_us_ += kPeriodUs) {
    const double a =
        0.52 * std::sin(std::numbers::pi * static_cast<double>(now_us_ - start_us) / 200'000);
    HandState hand = PalmDownHand(Vec(0, 200, 0));
    const Eigen::Matrix3d pitch = Eigen::AngleAxisd(a, Vec::UnitX()).toRotationMatrix();
    hand.palm_normal = pitch * hand.palm_normal;
    for (auto& finger : hand.fingers) {
      finger.tip_position_mm = hand.palm_position_mm + pitch * Vec(0, 0, -80);
    }
    Feed(hand);
  }
  Still(300);
  EXPECT_TRUE(seen_.empty());
}

TEST_F(GestureDetectorTest, HandLossMidTapCancelsIt) {
  Still(300);
  Run(
      60, [](double t) { return 15 * t / 60; }, [](double) { return Vec(0, 200, 0); });
  detector_.HandLost();
  Still(300);  // the hand is back at rest: no release completes a tap
  EXPECT_TRUE(seen_.empty());
}

TEST_F(GestureDetectorTest, HandLossBetweenTapsCancelsThePendingFirstTap) {
  Still(300);
  Tap(60, 50);
  detector_.HandLost();
  Still(50);
  Tap();
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kTap, GestureType::kTap));
}

TEST_F(GestureDetectorTest, TapsDuringTheRefractoryPeriodAreIgnored) {
  Still(300);
  Tap(60, 100);
  Tap(60, 100);  // double tap → refractory for 1 s
  seen_.clear();
  Tap(60, 100);
  Tap(60, 100);
  EXPECT_TRUE(seen_.empty());
  Still(params_.refractory_ms);
  Tap(60, 100);
  Tap(60, 100);
  EXPECT_THAT(Types(), ::testing::Contains(GestureType::kHarvestTrigger));
}

TEST_F(GestureDetectorTest, IgnoresStaleAndNonFiniteFrames) {
  Still(300);
  GestureEvents events;
  EXPECT_FALSE(detector_.Update(now_us_ - kPeriodUs, PalmDownHand(Vec(0, 200, 0), 30), &events));
  HandState broken = PalmDownHand(Vec(0, 200, 0), 30);
  broken.fingers[1].tip_position_mm.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(detector_.Update(now_us_, broken, &events));
  EXPECT_NEAR(*detector_.dip_depth_mm(), 0, 1e-9);
}

TEST_F(GestureDetectorTest, PinchTriggersHarvestWhenConfigured) {
  params_.harvest = HarvestGestureKind::kPinch;
  detector_ = GestureDetector(params_);
  Still(200, 0.1);
  Still(100, 0.9);  // pinch on
  Still(100, 0.7);  // above the off level: still the same pinch
  Still(100, 0.95);
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kPinch, GestureType::kHarvestTrigger));
  seen_.clear();
  Still(params_.refractory_ms);
  Tap(60, 100);
  Tap(60, 100);  // a double tap is reported but is not the harvest gesture now
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kTap, GestureType::kTap,
                                              GestureType::kDoubleTap));
}

TEST_F(GestureDetectorTest, PinchReArmsBelowTheOffLevelAndHandEnteringPinchedIsNoPinch) {
  Still(100, 0.9);  // the hand arrives pinched
  EXPECT_TRUE(seen_.empty());
  Still(100, 0.3);
  Still(100, 0.9);
  Still(100, 0.3);
  Still(1000, 0.9);
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kPinch, GestureType::kPinch));
}

// A real fingertip drifts 10-25 mm within 0.4 s. A tap on top of a steady drift (either way)
// and of a curving drift is still a tap, and the drift alone is none: the dip is measured
// against the line from its start to now, which follows the drift.
TEST_F(GestureDetectorTest, TapsOnADriftingFingertipAreFoundAndTheDriftAloneIsNoTap) {
  // sin² dips of 15 mm over 170 ms, onsets 300 ms apart, starting at 500 ms.
  const auto taps = [](double t) {
    double dip = 0;
    for (const double onset : {500.0, 800.0}) {
      const double s =
          t > onset && t < onset + 170 ? std::sin(std::numbers::pi * (t - onset) / 170) : 0;
      dip += 15 * s * s;
    }
    return dip;
  };
  const auto palm = [](double) { return Vec(0, 200, 0); };
  for (const double rate_mm_s : {-45.0, 45.0}) {
    for (const bool curving : {false, true}) {
      const auto drift = [&](double t) {
        return rate_mm_s * t * 1e-3 + (curving ? 10 * std::sin(2 * std::numbers::pi * t / 900) : 0);
      };
      seen_.clear();
      detector_.HandLost();
      Run(1500, drift, palm);
      EXPECT_TRUE(seen_.empty()) << rate_mm_s << " mm/s, curving " << curving;
      detector_.HandLost();
      Run(
          1500, [&](double t) { return drift(t) + taps(t); }, palm);
      EXPECT_THAT(Types(), ::testing::Contains(GestureType::kDoubleTap))
          << rate_mm_s << " mm/s, curving " << curving;
    }
  }
}

TEST_F(GestureDetectorTest, ACurlThatStopsIsNoTap) {
  Still(300);
  // 30 mm down in 80 ms and held: deep below the line from its start, but it never comes back.
  Run(
      600, [](double t) { return 30 * std::min(t / 80, 1.0); },
      [](double) { return Vec(0, 200, 0); });
  EXPECT_TRUE(seen_.empty());
}

TEST_F(GestureDetectorTest, TrackingJumpsAreNoTaps) {
  Still(300);
  // One frame 30 mm off, twice within 300 ms: too narrow and too fast for a fingertip.
  for (int i = 0; i < 2; ++i) {
    Run(
        10, [](double) { return 30.0; }, [](double) { return Vec(0, 200, 0); });
    Still(150);
  }
  EXPECT_TRUE(seen_.empty());
}

// Hysteresis: the other tap of a double tap may come back up by less than a full tap, before or
// after the full one; alone, or two of them, such dips are nothing.
TEST_F(GestureDetectorTest, AFlattenedTapAfterAFullTapMakesADoubleTap) {
  Still(300);
  Tap(60, 150);
  FlattenedTap(0, 300);
  EXPECT_THAT(Types(),
              ::testing::ElementsAre(GestureType::kTap, GestureType::kTap, GestureType::kDoubleTap,
                                     GestureType::kHarvestTrigger));
}

TEST_F(GestureDetectorTest, AFlattenedTapBeforeAFullTapMakesADoubleTap) {
  Still(300);
  FlattenedTap(0, 150);
  EXPECT_TRUE(seen_.empty()) << "a flattened dip alone is no tap";
  Run(
      130, [](double t) { return -22 + 15 * (1 - std::abs(t - 60) / 60); },
      [](double) { return Vec(0, 200, 0); });
  Still(300);
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kTap, GestureType::kDoubleTap,
                                              GestureType::kHarvestTrigger));
}

TEST_F(GestureDetectorTest, FlattenedTapsAloneAreNothing) {
  Still(300);
  FlattenedTap(0, 150);
  FlattenedTap(-22, 300);
  EXPECT_TRUE(seen_.empty());
  // The same with the full return fraction required of a double tap's partner: no double tap.
  params_.partner_return_fraction = params_.tap_return_fraction;
  GestureDetector strict(params_);
  std::swap(detector_, strict);
  seen_.clear();
  Still(300);
  Tap(60, 150);
  FlattenedTap(0, 300);
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kTap));
}

TEST_F(GestureDetectorTest, TwoTapsCloserThanOneTapCanTakeAreNoDoubleTap) {
  Still(300);
  Tap(40, 0);  // completes on the way up, ~60 ms in
  Tap(40, 0);  // ~90 ms later: under min_double_tap_interval_ms
  Still(300);
  EXPECT_THAT(Types(), ::testing::ElementsAre(GestureType::kTap, GestureType::kTap));
}

TEST(GestureConfigTest, ValidatesThresholdOrderAndHarvestGesture) {
  config::GestureConfig config;
  EXPECT_TRUE(ValidateGestureConfig(config, "hand.gestures").empty());
  config.set_min_tap_width_ms(200);
  config.set_pinch_off_strength(0.9);
  config.set_harvest_gesture(config::HARVEST_GESTURE_UNSPECIFIED);
  config.set_partner_return_fraction(0.3);  // above tap_return_fraction (0.25)
  std::vector<std::string> fields;
  for (const auto& issue : ValidateGestureConfig(config, "hand.gestures"))
    fields.push_back(issue.field);
  EXPECT_THAT(fields, ::testing::ElementsAre(
                          "hand.gestures.harvest_gesture", "hand.gestures.partner_return_fraction",
                          "hand.gestures.min_tap_width_ms", "hand.gestures.pinch_off_strength"));
  config.set_harvest_gesture(config::PINCH);
  EXPECT_EQ(ToParams(config).harvest, HarvestGestureKind::kPinch);
  EXPECT_EQ(ToParams(config).min_tap_width_ms, 200);
  EXPECT_EQ(ToParams(config).partner_return_fraction, 0.3);
}

}  // namespace
}  // namespace handpick::hand
