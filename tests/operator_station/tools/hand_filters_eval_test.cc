// Palm filters measured with the offline evaluation code (operator_station/tools): the causal
// LWLR against the seed's centred smoother and weighted least squares, and the One Euro
// filter's jitter.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "operator_station/tools/filter_metrics.h"
#include "operator_station/tools/lwlr_centered.h"
#include "shared/hand/lwlr_filter.h"
#include "shared/hand/one_euro_filter.h"

namespace handpick::tools {
namespace {

using hand::LwlrFilter;
using hand::LwlrParams;
using hand::OneEuroFilter;
using hand::OneEuroParams;
using hand::TimedPosition;
using Vec = Eigen::Vector3d;

// Timestamps at a frame rate that changes between 37 and 115 fps every few frames.
std::vector<std::int64_t> VariableRateTimes(std::size_t count) {
  const std::int64_t periods_us[] = {8696, 27027, 13514, 9009, 20408};
  std::vector<std::int64_t> times{1'000'000};
  while (times.size() < count) times.push_back(times.back() + periods_us[(times.size() / 7) % 5]);
  return times;
}

// ---- LWLR ----

// Independent weighted least squares (Eigen, explicit design matrix) of y = a + b t at t_eval.
Vec ReferenceLwlr(const std::vector<TimedPosition>& samples, std::size_t first, std::size_t last,
                  std::int64_t t_eval_us, double tau_s) {
  const auto n = static_cast<Eigen::Index>(last - first + 1);
  Eigen::MatrixXd design(n, 2);
  Eigen::MatrixXd values(n, 3);
  Eigen::VectorXd weights(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& s = samples[first + static_cast<std::size_t>(k)];
    const double t = static_cast<double>(s.timestamp_us - t_eval_us) * 1e-6;
    design.row(k) << 1, t;
    values.row(k) = s.position_mm.transpose();
    weights(k) = std::exp(-t * t / (2 * tau_s * tau_s));
  }
  const Eigen::MatrixXd normal = design.transpose() * weights.asDiagonal() * design;
  const Eigen::MatrixXd coef =
      normal.ldlt().solve(design.transpose() * weights.asDiagonal() * values);
  return coef.row(0).transpose();
}

std::vector<TimedPosition> PolynomialSamples(const std::vector<std::int64_t>& times, const Vec& c0,
                                             const Vec& c1, const Vec& c2) {
  std::vector<TimedPosition> samples;
  for (const std::int64_t t_us : times) {
    const double t = static_cast<double>(t_us) * 1e-6;
    samples.push_back({t_us, c0 + c1 * t + c2 * t * t});
  }
  return samples;
}

TEST(LwlrTest, CausalAndCentredReproduceALineExactlyAtVariableFrameRate) {
  const auto samples =
      PolynomialSamples(VariableRateTimes(150), Vec(3, 200, -10), Vec(120, -40, 75), Vec::Zero());
  LwlrFilter causal(LwlrParams{30, 90, 32});
  std::vector<Vec> centred(samples.size());
  ASSERT_TRUE(SmoothLwlrCentered(samples, 30, 90, centred));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Vec out = *causal.Filter(samples[i].timestamp_us, samples[i].position_mm).position_mm;
    EXPECT_LT((out - samples[i].position_mm).norm(), 1e-6) << "causal, sample " << i;
    EXPECT_LT((centred[i] - samples[i].position_mm).norm(), 1e-6) << "centred, sample " << i;
  }
}

TEST(LwlrTest, CausalAndCentredMatchWeightedLeastSquaresOnAQuadratic) {
  const auto times = VariableRateTimes(120);
  const auto samples =
      PolynomialSamples(times, Vec(0, 200, 0), Vec(50, 0, -20), Vec(400, -300, 90));
  const double tau_s = 0.03, window_us = 90'000;
  LwlrFilter causal(LwlrParams{30, 90, 64});
  std::vector<Vec> centred(samples.size());
  ASSERT_TRUE(SmoothLwlrCentered(samples, 30, 90, centred));
  std::size_t first = 0, last = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Vec out = *causal.Filter(samples[i].timestamp_us, samples[i].position_mm).position_mm;
    while (samples[i].timestamp_us - samples[first].timestamp_us > window_us) ++first;
    EXPECT_LT((out - ReferenceLwlr(samples, first, i, samples[i].timestamp_us, tau_s)).norm(),
              1e-6);
    while (last + 1 < samples.size() &&
           samples[last + 1].timestamp_us - samples[i].timestamp_us <= window_us) {
      ++last;
    }
    EXPECT_LT(
        (centred[i] - ReferenceLwlr(samples, first, last, samples[i].timestamp_us, tau_s)).norm(),
        1e-6);
  }
  // On a convex curve the centred fit sits above it by c2 × (weighted variance of the times);
  // the one-sided fit extrapolates a chord and sits below it.
  const std::size_t mid = samples.size() / 2;
  EXPECT_GT(centred[mid].x() - samples[mid].position_mm.x(), 0);
  LwlrFilter replay(LwlrParams{30, 90, 64});
  Vec causal_mid;
  for (std::size_t i = 0; i <= mid; ++i) {
    causal_mid = *replay.Filter(samples[i].timestamp_us, samples[i].position_mm).position_mm;
  }
  EXPECT_LT(causal_mid.x() - samples[mid].position_mm.x(), 0);
}

TEST(LwlrTest, CentredSmootherRefusesMismatchedOrUnorderedInput) {
  std::vector<TimedPosition> samples{{0, Vec::Zero()}, {10, Vec::Ones()}};
  std::vector<Vec> out(1);
  EXPECT_FALSE(SmoothLwlrCentered(samples, 30, 90, out));
  out.resize(2);
  samples[1].timestamp_us = 0;
  EXPECT_FALSE(SmoothLwlrCentered(samples, 30, 90, out));
}

// ---- One Euro ----

TEST(OneEuroFilterTest, ReducesJitterOnANoisyConstantInput) {
  OneEuroFilter filter(OneEuroParams{1.0, 0.02, 1.0});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 1.0);
  std::vector<Vec> raw, filtered;
  for (std::int64_t i = 0; i < 1000; ++i) {
    raw.push_back(Vec(noise(rng), 200 + noise(rng), noise(rng)));
    filtered.push_back(*filter.Filter(i * 9'000, raw.back()).position_mm);
  }
  const std::span<const Vec> settled_raw(raw.begin() + 100, raw.end());
  const std::span<const Vec> settled_filtered(filtered.begin() + 100, filtered.end());
  EXPECT_LT(*RmsStepMm(settled_filtered), 0.2 * *RmsStepMm(settled_raw));
  EXPECT_LT(*RmsDeviationFromLocalMeanMm(settled_filtered, 10),
            0.3 * *RmsDeviationFromLocalMeanMm(settled_raw, 10));
}

}  // namespace
}  // namespace handpick::tools
