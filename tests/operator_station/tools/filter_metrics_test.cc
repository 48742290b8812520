// Filter evaluation metrics on synthetic signals with known answers.
#include "operator_station/tools/filter_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "shared/hand/one_euro_filter.h"

namespace handpick::tools {
namespace {

using Vec = Eigen::Vector3d;

// A smooth, non-periodic-looking 3-D motion, mm, at time `t_s`.
Vec Motion(double t_s) {
  return Vec(40 * std::sin(2.1 * t_s) + 10 * std::sin(5.3 * t_s), 200 + 25 * std::cos(1.7 * t_s),
             15 * std::sin(3.1 * t_s + 0.4));
}

TEST(JitterTest, RmsStepOfAnAlternatingSignalIsItsSwing) {
  std::vector<Vec> positions;
  for (int i = 0; i < 100; ++i) positions.push_back(Vec(i % 2 == 0 ? 0.0 : 3.0, 4 * (i % 2), 0));
  EXPECT_DOUBLE_EQ(*RmsStepMm(positions), 5.0);
  EXPECT_FALSE(RmsStepMm(std::vector<Vec>{Vec::Zero()}).has_value());
}

TEST(JitterTest, RmsDeviationFromLocalMeanMatchesTheNoiseLevel) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 0.5);
  std::vector<Vec> positions;
  for (int i = 0; i < 20000; ++i)
    positions.push_back(Vec(noise(rng), 200 + noise(rng), noise(rng)));
  // Three axes of σ = 0.5 mm: expected distance RMS √3 × 0.5, shrunk by the mean's own noise.
  const double half_window = 25;
  const double expected = std::sqrt(3.0) * 0.5 * std::sqrt(1 - 1 / (2 * half_window + 1));
  EXPECT_NEAR(*RmsDeviationFromLocalMeanMm(positions, 25), expected, 0.02);
  std::vector<Vec> still(50, Vec(1, 2, 3));
  EXPECT_DOUBLE_EQ(*RmsDeviationFromLocalMeanMm(still, 5), 0);
}

class LagTest : public ::testing::Test {
 protected:
  void Sample(std::int64_t period_us, std::int64_t delay_us) {
    for (std::int64_t t = 0; t < 4'000'000; t += period_us) {
      times_.push_back(t);
      reference_.push_back(Motion(static_cast<double>(t) * 1e-6));
      delayed_.push_back(Motion(static_cast<double>(t - delay_us) * 1e-6));
    }
  }
  std::vector<std::int64_t> times_;
  std::vector<Vec> reference_, delayed_;
};

TEST_F(LagTest, APureDelayGivesExactlyThatLag) {
  Sample(10'000, 40'000);
  EXPECT_DOUBLE_EQ(*EstimateLagMs(times_, reference_, delayed_, {200, 1}), 40);
  EXPECT_DOUBLE_EQ(*EstimateLagMs(times_, reference_, reference_, {200, 1}), 0);
  // A signal ahead of the reference has a negative lag.
  EXPECT_DOUBLE_EQ(*EstimateLagMs(times_, delayed_, reference_, {200, 1}), -40);
}

TEST_F(LagTest, DelayBetweenSamplesIsFoundThroughInterpolation) {
  Sample(9'000, 25'000);  // 25 ms is not a multiple of the 9 ms period
  EXPECT_NEAR(*EstimateLagMs(times_, reference_, delayed_, {100, 0.5}), 25, 0.5);
}

TEST_F(LagTest, AFirstOrderLowPassLagsByItsTimeConstant) {
  Sample(5'000, 0);
  // Slow motion compared with the cutoff: the low-pass acts as a delay of its time constant.
  hand::OneEuroFilter low_pass(hand::OneEuroParams{4.0, 0.0, 1.0});
  std::vector<Vec> filtered;
  for (std::size_t i = 0; i < times_.size(); ++i) {
    filtered.push_back(*low_pass.Filter(times_[i], reference_[i]).position_mm);
  }
  const double time_constant_ms = 1e3 / (2 * std::numbers::pi * 4.0);
  EXPECT_NEAR(*EstimateLagMs(times_, reference_, filtered, {150, 1}), time_constant_ms, 6);
}

TEST_F(LagTest, RefusesBadInput) {
  Sample(10'000, 0);
  std::vector<Vec> short_series(reference_.begin(), reference_.begin() + 5);
  EXPECT_FALSE(EstimateLagMs(times_, reference_, short_series).has_value());
  std::vector<Vec> flat(reference_.size(), Vec(1, 1, 1));
  EXPECT_FALSE(EstimateLagMs(times_, flat, flat).has_value());
  std::swap(times_[3], times_[4]);
  EXPECT_FALSE(EstimateLagMs(times_, reference_, reference_).has_value());
}

TEST(OvershootTest, MeasuresHowFarAStepResponsePassesItsTarget) {
  const Vec start(0, 200, 0), end(30, 200, 40);  // a 50 mm step
  const Vec direction = (end - start) / 50;
  std::vector<Vec> response{start, start + 30 * direction, end + 4 * direction,
                            end + 2.5 * direction + Vec(0, 3, 0), end};
  EXPECT_DOUBLE_EQ(*OvershootMm(response, start, end), 4);
  std::vector<Vec> damped{start, start + 25 * direction, end - 0.1 * direction};
  EXPECT_DOUBLE_EQ(*OvershootMm(damped, start, end), 0);
  EXPECT_FALSE(OvershootMm(damped, start, start).has_value());
}

}  // namespace
}  // namespace handpick::tools
