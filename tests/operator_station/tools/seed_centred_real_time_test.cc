// The seed's centred LWLR in real time: the value for t - half window at frame time t, from
// no sample after t, and its lag on a ramp is the half window.
#include "operator_station/tools/seed_centred_real_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "operator_station/tools/filter_metrics.h"
#include "operator_station/tools/lwlr_centered.h"

namespace handpick::tools {
namespace {

using Vec = Eigen::Vector3d;

// A palm moving along a line at 300 mm/s in x, sampled at a frame rate that varies.
std::vector<hand::TimedPosition> Ramp(std::size_t count) {
  const std::int64_t periods_us[] = {9'091, 8'696, 13'514, 9'009, 27'027};
  std::vector<hand::TimedPosition> samples;
  std::int64_t t_us = 1'000'000;
  for (std::size_t i = 0; i < count; ++i) {
    samples.push_back({t_us, Vec(0.3 * static_cast<double>(t_us - 1'000'000) * 1e-3, 200, 0)});
    t_us += periods_us[(i / 5) % 5];
  }
  return samples;
}

std::vector<Vec> Delayed(const std::vector<hand::TimedPosition>& samples,
                         SeedCentredOptions options) {
  std::vector<Vec> out(samples.size());
  EXPECT_TRUE(SeedCentredRealTime(samples, options, out));
  return out;
}

TEST(SeedCentredRealTimeTest, GivesTheRampsValueHalfAWindowAgo) {
  const auto samples = Ramp(120);
  const std::vector<Vec> out = Delayed(samples, {30, 45});
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double since_start_ms = static_cast<double>(samples[i].timestamp_us - 1'000'000) * 1e-3;
    // A line fit is exact on a line; the track's first 45 ms are centred on its first sample.
    const double expected_x_mm = since_start_ms < 45 ? 0 : 0.3 * (since_start_ms - 45);
    EXPECT_NEAR(out[i].x(), expected_x_mm, 1e-6) << i;
    EXPECT_NEAR(out[i].y(), 200, 1e-9);
  }
}

TEST(SeedCentredRealTimeTest, LagsASlowMovementByTheHalfWindow) {
  // A 1 Hz, 40 mm sway (a ramp correlates equally at every lag).
  std::vector<hand::TimedPosition> samples = Ramp(300);
  std::vector<std::int64_t> t;
  std::vector<Vec> truth;
  for (auto& s : samples) {
    const double t_s = static_cast<double>(s.timestamp_us) * 1e-6;
    s.position_mm = Vec(40 * std::sin(2 * std::numbers::pi * t_s), 200, 0);
    t.push_back(s.timestamp_us);
    truth.push_back(s.position_mm);
  }
  for (const double half_window_ms : {30.0, 45.0, 60.0}) {
    const std::vector<Vec> out = Delayed(samples, {30, half_window_ms});
    const auto lag_ms = EstimateLagMs(std::span(t).subspan(20), std::span(truth).subspan(20),
                                      std::span(out).subspan(20));
    ASSERT_TRUE(lag_ms.has_value());
    EXPECT_NEAR(*lag_ms, half_window_ms, 2.0);
  }
}

TEST(SeedCentredRealTimeTest, UsesNoSampleAfterTheFrameTime) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.5);
  auto samples = Ramp(80);
  for (auto& s : samples) s.position_mm += Vec(noise(rng), noise(rng), noise(rng));
  const std::vector<Vec> before = Delayed(samples, {30, 45});
  for (std::size_t i = 40; i < samples.size(); ++i) samples[i].position_mm += Vec(50, -20, 9);
  const std::vector<Vec> after = Delayed(samples, {30, 45});
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(before[i], after[i]) << i;
  EXPECT_NE(before[40], after[40]);
}

TEST(SeedCentredRealTimeTest, MatchesTheOfflineSmootherDelayedWhereTheCentreIsASample) {
  // At a constant 10 ms period the centre t - 40 ms is a sample: the same fit as offline.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 1.0);
  std::vector<hand::TimedPosition> samples;
  for (std::int64_t i = 0; i < 60; ++i) {
    samples.push_back({i * 10'000, Vec(noise(rng), 200 + noise(rng), noise(rng))});
  }
  const std::vector<Vec> delayed = Delayed(samples, {30, 40});
  std::vector<Vec> offline(samples.size());
  ASSERT_TRUE(SmoothLwlrCentered(samples, 30, 40, offline));
  for (std::size_t i = 4; i < samples.size(); ++i) {
    EXPECT_TRUE(delayed[i].isApprox(offline[i - 4], 1e-9)) << i;
  }
}

TEST(SeedCentredRealTimeTest, RefusesMismatchedSizesAndUnorderedTimestamps) {
  auto samples = Ramp(10);
  std::vector<Vec> out(9);
  EXPECT_FALSE(SeedCentredRealTime(samples, {}, out));
  out.resize(10);
  samples[5].timestamp_us = samples[4].timestamp_us;
  EXPECT_FALSE(SeedCentredRealTime(samples, {}, out));
}

}  // namespace
}  // namespace handpick::tools
