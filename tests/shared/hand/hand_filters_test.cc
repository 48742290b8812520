// Palm filters: stream guards (NaN, stale and duplicate timestamps, reset), the deadband,
// the causal LWLR, the One Euro filter and the configured chain (the centred LWLR and the
// jitter metrics, offline evaluation code, are tested in tests/operator_station/tools).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "shared/hand/deadband_filter.h"
#include "shared/hand/filter_chain_config.h"
#include "shared/hand/lwlr_filter.h"
#include "shared/hand/one_euro_filter.h"

namespace handpick::hand {
namespace {

using ::testing::HasSubstr;
using Vec = Eigen::Vector3d;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Timestamps at a frame rate that changes between 37 and 115 fps every few frames.
std::vector<std::int64_t> VariableRateTimes(std::size_t count) {
  const std::int64_t periods_us[] = {8696, 27027, 13514, 9009, 20408};
  std::vector<std::int64_t> times{1'000'000};
  while (times.size() < count) times.push_back(times.back() + periods_us[(times.size() / 7) % 5]);
  return times;
}

// ---- Guards every filter shares (parameterised over the filter kinds). ----

struct FilterCase {
  const char* name;
  std::function<std::unique_ptr<PositionFilter>()> make;
};

class EveryFilterTest : public ::testing::TestWithParam<FilterCase> {
 protected:
  std::unique_ptr<PositionFilter> filter_ = GetParam().make();
};

TEST_P(EveryFilterTest, RejectsNonFiniteSamplesWithoutTouchingState) {
  const Vec p(10, 200, -5);
  ASSERT_EQ(filter_->Filter(1000, p).status, SampleStatus::kAccepted);
  for (const Vec& bad : {Vec(kNaN, 0, 0), Vec(0, std::numeric_limits<double>::infinity(), 0)}) {
    const FilterResult result = filter_->Filter(2000, bad);
    EXPECT_EQ(result.status, SampleStatus::kRejectedNotFinite);
    ASSERT_TRUE(result.position_mm.has_value());
    EXPECT_TRUE(result.position_mm->isApprox(p));
  }
  EXPECT_EQ(filter_->counters().rejected_not_finite, 2u);
  // The NaN left no trace: the next sample at the same time is accepted and finite.
  const FilterResult next = filter_->Filter(2000, p);
  EXPECT_EQ(next.status, SampleStatus::kAccepted);
  EXPECT_TRUE(next.position_mm->allFinite());
}

TEST_P(EveryFilterTest, NaNAsFirstSampleLeavesNoOutput) {
  EXPECT_FALSE(filter_->Filter(1000, Vec(kNaN, kNaN, kNaN)).position_mm.has_value());
  EXPECT_FALSE(filter_->output().has_value());
}

TEST_P(EveryFilterTest, SkipsDuplicateAndEarlierTimestamps) {
  filter_->Filter(5000, Vec(0, 200, 0));
  const Vec held = *filter_->Filter(6000, Vec(1, 200, 0)).position_mm;
  for (const std::int64_t stale_us : {6000, 5500, -1}) {
    const FilterResult result = filter_->Filter(stale_us, Vec(50, 250, 50));
    EXPECT_EQ(result.status, SampleStatus::kSkippedStale);
    EXPECT_TRUE(result.position_mm->isApprox(held));
  }
  EXPECT_EQ(filter_->counters().skipped_stale, 3u);
  EXPECT_EQ(filter_->counters().accepted, 2u);
}

TEST_P(EveryFilterTest, ResetStartsAtTheNewPositionWithoutDrag) {
  for (std::int64_t t = 0; t < 50; ++t) filter_->Filter(t * 10'000, Vec(-100, 150, 80));
  filter_->Reset();
  EXPECT_FALSE(filter_->output().has_value());
  const Vec reentry(90, 260, -70);
  EXPECT_TRUE(filter_->Filter(600'000, reentry).position_mm->isApprox(reentry));
  // An earlier timestamp is fine after a reset: the stream starts over.
  filter_->Reset();
  EXPECT_EQ(filter_->Filter(1, reentry).status, SampleStatus::kAccepted);
}

TEST_P(EveryFilterTest, HoldsAConstantInputAcrossFrameRateChanges) {
  const Vec p(12.5, 180, -30);
  for (const std::int64_t t : VariableRateTimes(200)) {
    const FilterResult result = filter_->Filter(t, p);
    ASSERT_EQ(result.status, SampleStatus::kAccepted);
    EXPECT_LT((*result.position_mm - p).norm(), 1e-9);
  }
}

TEST_P(EveryFilterTest, StaysFiniteAtExtremeValuesAndIntervals) {
  const std::int64_t times_us[] = {0, 1, 2, 1'000'000'000, 1'000'000'001, 4'000'000'000'000};
  double sign = 1;
  for (const std::int64_t t : times_us) {
    sign = -sign;
    EXPECT_TRUE(filter_->Filter(t, Vec(1e6 * sign, -1e6 * sign, 1e-9)).position_mm->allFinite());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Filters, EveryFilterTest,
    ::testing::Values(
        FilterCase{"deadband", [] { return std::make_unique<DeadbandFilter>(DeadbandParams{}); }},
        FilterCase{"lwlr", [] { return std::make_unique<LwlrFilter>(LwlrParams{}); }},
        FilterCase{"one_euro", [] { return std::make_unique<OneEuroFilter>(OneEuroParams{}); }},
        FilterCase{"chain",
                   [] {
                     config::FilterChainConfig config;
                     config.set_order("lwlr,one_euro,deadband");
                     return std::unique_ptr<PositionFilter>(MakeFilterChain(config));
                   }}),
    [](const auto& info) { return std::string(info.param.name); });

// ---- Deadband ----

TEST(DeadbandFilterTest, HoldsStillWhileTheInputStaysInsideTheBox) {
  DeadbandFilter deadband(DeadbandParams{Vec(2.0, 1.9, 1.4)});
  const Vec rest(5, 200, -3);
  deadband.Filter(0, rest);
  const Vec offsets[] = {Vec(0.99, 0.94, 0.69), Vec(-0.99, -0.94, -0.69), Vec(0.5, -0.9, 0.1)};
  std::int64_t t = 0;
  for (const Vec& offset : offsets) {
    EXPECT_EQ(*deadband.Filter(t += 10'000, rest + offset).position_mm, rest);
  }
}

TEST(DeadbandFilterTest, FollowsBeyondTheBoxWithTheInputOnItsEdge) {
  DeadbandFilter deadband(DeadbandParams{Vec(2.0, 1.9, 1.4)});
  deadband.Filter(0, Vec(0, 200, 0));
  // Only x leaves the box: x follows 1.0 mm behind, y and z stay.
  EXPECT_TRUE(deadband.Filter(10'000, Vec(5, 200.5, 0.5)).position_mm->isApprox(Vec(4, 200, 0)));
  EXPECT_TRUE(deadband.Filter(20'000, Vec(9, 200, 0)).position_mm->isApprox(Vec(8, 200, 0)));
  // Turning back inside the box holds again.
  EXPECT_TRUE(deadband.Filter(30'000, Vec(7.5, 200, 0)).position_mm->isApprox(Vec(8, 200, 0)));
  EXPECT_TRUE(deadband.Filter(40'000, Vec(0, 190, -7)).position_mm->isApprox(Vec(1, 190.95, -6.3)));
}

// ---- LWLR ----

TEST(LwlrTest, ForgetsSamplesOlderThanTheWindow) {
  LwlrFilter lwlr(LwlrParams{30, 50, 32});
  std::int64_t t = 0;
  for (; t < 200'000; t += 10'000) lwlr.Filter(t, Vec(0, 200, 0));
  Vec out;
  for (; t <= 260'000; t += 10'000) out = *lwlr.Filter(t, Vec(20, 200, 0)).position_mm;
  EXPECT_LT((out - Vec(20, 200, 0)).norm(), 1e-9);
}

// ---- One Euro ----

TEST(OneEuroFilterTest, TracksARampWithTheLagItsAdaptiveCutoffPredicts) {
  const OneEuroParams params{1.0, 0.02, 1.0};
  const double speed_mm_s = 150;
  for (const std::int64_t period_us : {8'700, 27'000}) {  // 115 and 37 fps
    OneEuroFilter filter(params);
    Vec out;
    double x = 0;
    for (std::int64_t t = 0; t <= 3'000'000; t += period_us) {
      x = speed_mm_s * static_cast<double>(t) * 1e-6;
      out = *filter.Filter(t, Vec(x, 200, 0)).position_mm;
    }
    // Steady state of the exponential smoother on a ramp: behind by speed × time constant.
    const double cutoff_hz = params.min_cutoff_hz + params.beta_per_mm * speed_mm_s;
    const double expected_lag_mm = speed_mm_s / (2 * std::numbers::pi * cutoff_hz);
    EXPECT_NEAR(x - out.x(), expected_lag_mm, 0.01 * expected_lag_mm) << period_us;
    EXPECT_NEAR(out.y(), 200, 1e-9);
  }
}

TEST(OneEuroFilterTest, HigherBetaLagsLessOnTheSameRamp) {
  auto lag_with_beta = [](double beta) {
    OneEuroFilter filter(OneEuroParams{1.0, beta, 1.0});
    double x = 0, out = 0;
    for (std::int64_t t = 0; t <= 2'000'000; t += 10'000) {
      x = 0.2 * static_cast<double>(t) * 1e-3;
      out = filter.Filter(t, Vec(x, 0, 0)).position_mm->x();
    }
    return x - out;
  };
  EXPECT_LT(lag_with_beta(0.05), 0.5 * lag_with_beta(0.0));
}

// ---- Chain from configuration ----

TEST(FilterChainConfigTest, ParsesStageNamesInOrder) {
  const FilterOrder order = ParseFilterOrder(" one_euro , deadband,lwlr", "hand.filters.order");
  EXPECT_TRUE(order.issues.empty());
  EXPECT_THAT(order.kinds, ::testing::ElementsAre(FilterKind::kOneEuro, FilterKind::kDeadband,
                                                  FilterKind::kLwlr));
  EXPECT_TRUE(ParseFilterOrder("  ", "f").kinds.empty());
  EXPECT_TRUE(ParseFilterOrder("  ", "f").issues.empty());
}

TEST(FilterChainConfigTest, ReportsUnknownAndRepeatedStages) {
  const FilterOrder order = ParseFilterOrder("kalman,lwlr,lwlr,", "hand.filters.order");
  ASSERT_EQ(order.issues.size(), 3u);
  EXPECT_EQ(order.issues[0].field, "hand.filters.order");
  EXPECT_THAT(order.issues[0].reason, HasSubstr("\"kalman\""));
  EXPECT_THAT(order.issues[1].reason, HasSubstr("listed twice"));
  EXPECT_THAT(order.issues[2].reason, HasSubstr("unknown filter \"\""));
  config::FilterChainConfig config;
  config.set_order("kalman");
  EXPECT_THROW(MakeFilterChain(config), config::ConfigError);
}

TEST(FilterChainConfigTest, AppliesStagesInTheConfiguredOrderWithTheirParameters) {
  config::FilterChainConfig config;
  config.set_order("deadband");
  config.mutable_deadband()->set_x_mm(10);
  auto chain = MakeFilterChain(config);
  EXPECT_EQ(chain->stage_count(), 1u);
  chain->Filter(0, Vec(0, 0, 0));
  EXPECT_EQ(chain->Filter(10'000, Vec(4.9, 0, 0)).position_mm->x(), 0);
  EXPECT_DOUBLE_EQ(chain->Filter(20'000, Vec(8, 0, 0)).position_mm->x(), 3);

  // Two stages in either order give different outputs on the same input.
  auto run = [](const char* order) {
    config::FilterChainConfig c;
    c.set_order(order);
    auto f = MakeFilterChain(c);
    Vec out;
    for (std::int64_t i = 0; i < 40; ++i) {
      out =
          *f->Filter(i * 10'000, Vec(std::sin(0.3 * static_cast<double>(i)) * 3, 0, 0)).position_mm;
    }
    return out.x();
  };
  EXPECT_NE(run("one_euro,deadband"), run("deadband,one_euro"));
  config::FilterChainConfig empty;
  empty.set_order("");
  auto pass = MakeFilterChain(empty);
  EXPECT_EQ(*pass->Filter(0, Vec(1, 2, 3)).position_mm, Vec(1, 2, 3));
}

}  // namespace
}  // namespace handpick::hand
