// The camera's congestion control alone: the loss-based rate of one viewer and the shared
// encoder's rate over several viewers, on a clock the test supplies.
#include "robot_server/camera/loss_based_bitrate.h"

#include <gtest/gtest.h>

namespace handpick::camera {
namespace {

using namespace std::chrono_literals;
using Clock = LossBasedBitrate::Clock;

constexpr BitrateLimits kLimits{.min_kbps = 300, .max_kbps = 1500};

ReceiverReport Loss(double fraction) { return {.fraction_lost = fraction}; }

TEST(LossBasedBitrate, StartsAtTheConfiguredMaximum) {
  EXPECT_EQ(LossBasedBitrate(kLimits).kbps(), 1500);
}

TEST(LossBasedBitrate, HeavyLossLowersTheRateByHalfTheLoss) {
  LossBasedBitrate rate(kLimits);
  const Clock::time_point t0{};
  EXPECT_EQ(rate.OnReport(Loss(0.20), t0), 1350);       // 1500 × (1 − 0.10)
  EXPECT_EQ(rate.OnReport(Loss(0.40), t0 + 1s), 1080);  // 1350 × (1 − 0.20)
}

TEST(LossBasedBitrate, ModerateLossHoldsTheRate) {
  LossBasedBitrate rate(kLimits);
  const Clock::time_point t0{};
  rate.OnReport(Loss(0.5), t0);  // 1125
  for (int i = 1; i <= 10; ++i) {
    EXPECT_EQ(rate.OnReport(Loss(i % 2 ? 0.03 : 0.095), t0 + i * 1s), 1125) << "report " << i;
  }
}

TEST(LossBasedBitrate, ALossFreeLinkGrowsEightPercentPerSecond) {
  LossBasedBitrate rate(kLimits);
  const Clock::time_point t0{};
  rate.OnReport(Loss(1.0), t0);  // 750
  EXPECT_EQ(rate.OnReport(Loss(0.0), t0 + 1s), 810);
  EXPECT_EQ(rate.OnReport(Loss(0.01), t0 + 1500ms), 841);  // 810 × 1.08^0.5
}

TEST(LossBasedBitrate, AGapInTheReportsGrowsTheRateNoMoreThanTwoSecondsWorth) {
  LossBasedBitrate rate(kLimits);
  const Clock::time_point t0{};
  rate.OnReport(Loss(1.0), t0);  // 750
  // 30 s without a report (a cut link) count as 2 s: 750 × 1.08² = 874.8.
  EXPECT_EQ(rate.OnReport(Loss(0.0), t0 + 30s), 874);
}

TEST(LossBasedBitrate, StaysWithinItsLimits) {
  LossBasedBitrate rate(kLimits);
  Clock::time_point now{};
  for (int i = 0; i < 50; ++i) rate.OnReport(Loss(0.6), now += 1s);
  EXPECT_EQ(rate.kbps(), 300);
  for (int i = 0; i < 100; ++i) rate.OnReport(Loss(0.0), now += 1s);
  EXPECT_EQ(rate.kbps(), 1500);
  EXPECT_EQ(rate.OnReport(Loss(-1.0), now += 1s), 1500) << "a nonsense fraction counts as 0";
  EXPECT_EQ(rate.OnReport(Loss(7.0), now += 1s), 750) << "a nonsense fraction counts as 1";
}

TEST(SharedEncoderBitrate, FollowsTheWorstViewer) {
  SharedEncoderBitrate encoder(kLimits);
  const Clock::time_point t0{};
  EXPECT_EQ(encoder.Update({}, t0), 1500) << "no viewer: the configured bitrate";
  EXPECT_EQ(encoder.Update({{1, 1, Loss(0.0)}, {2, 1, Loss(0.4)}}, t0), 1200);
  EXPECT_EQ(encoder.Update({{1, 2, Loss(0.0)}, {2, 2, Loss(0.4)}}, t0 + 1s), 960);
}

TEST(SharedEncoderBitrate, ARepeatedReportIsNotCountedTwice) {
  SharedEncoderBitrate encoder(kLimits);
  const Clock::time_point t0{};
  EXPECT_EQ(encoder.Update({{1, 1, Loss(0.4)}}, t0), 1200);
  EXPECT_EQ(encoder.Update({{1, 1, Loss(0.4)}}, t0 + 250ms), 1200);
  EXPECT_EQ(encoder.Update({{1, 1, Loss(0.4)}}, t0 + 500ms), 1200);
  EXPECT_EQ(encoder.Update({{1, 2, Loss(0.4)}}, t0 + 1s), 960);
}

TEST(SharedEncoderBitrate, AViewerWithoutAReportYetDoesNotLowerIt) {
  SharedEncoderBitrate encoder(kLimits);
  EXPECT_EQ(encoder.Update({{1, 0, Loss(0.9)}}, Clock::time_point{}), 1500);
}

TEST(SharedEncoderBitrate, AViewerThatLeftNoLongerHoldsItDown) {
  SharedEncoderBitrate encoder(kLimits);
  const Clock::time_point t0{};
  encoder.Update({{1, 1, Loss(0.0)}, {2, 1, Loss(1.0)}}, t0);
  EXPECT_EQ(encoder.Update({{1, 2, Loss(0.0)}}, t0 + 1s), 1500);
  EXPECT_EQ(encoder.Update({{1, 2, Loss(0.0)}, {2, 1, Loss(1.0)}}, t0 + 2s), 750)
      << "a viewer that joins again starts afresh from the maximum (not from its old 750)";
}

TEST(SharedEncoderBitrate, AViewerSilentForFiveSecondsNoLongerHoldsTheOthersDown) {
  SharedEncoderBitrate encoder(kLimits);
  const Clock::time_point t0{};
  EXPECT_EQ(encoder.Update({{1, 1, Loss(0.0)}, {2, 1, Loss(1.0)}}, t0), 750);
  EXPECT_EQ(encoder.Update({{1, 2, Loss(0.0)}, {2, 1, Loss(1.0)}}, t0 + 4s), 750)
      << "silent for 4 s: still counted";
  EXPECT_EQ(encoder.Update({{1, 3, Loss(0.0)}, {2, 1, Loss(1.0)}}, t0 + 6s), 1500);
}

TEST(SharedEncoderBitrate, WhenEveryViewerIsSilentTheRateHolds) {
  SharedEncoderBitrate encoder(kLimits);
  const Clock::time_point t0{};
  EXPECT_EQ(encoder.Update({{1, 1, Loss(0.6)}}, t0), 1050);
  EXPECT_EQ(encoder.Update({{1, 1, Loss(0.6)}}, t0 + 30s), 1050) << "a cut link: held";
  EXPECT_EQ(encoder.Update({{1, 2, Loss(0.0)}}, t0 + 31s), 1224) << "back: 1050 × 1.08²";
}

}  // namespace
}  // namespace handpick::camera
