// The speed gate: single and short glitches removed, a persistent jump accepted after
// max_rejected_frames as a relocation (later chain stages restart there), NaN and stale
// samples left to the stream guards, and speeds measured over each frame's own interval.
#include "shared/hand/speed_gate_filter.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "shared/hand/filter_chain_config.h"

namespace handpick::hand {
namespace {

using Vec = Eigen::Vector3d;

constexpr std::int64_t kPeriod110FpsUs = 9'091;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A palm moving steadily along x at 200 mm/s, sampled at 110 fps.
Vec SteadyPalm(std::int64_t t_us) {
  return Vec(-50 + 200 * static_cast<double>(t_us) * 1e-6, 180, 10);
}

TEST(SpeedGateFilterTest, SingleGlitchIsReplacedByTheLastAcceptedPosition) {
  SpeedGateFilter gate(SpeedGateParams{3000, 3});
  std::int64_t t_us = 0;
  for (int i = 0; i < 10; ++i, t_us += kPeriod110FpsUs) {
    EXPECT_TRUE(gate.Filter(t_us, SteadyPalm(t_us)).position_mm->isApprox(SteadyPalm(t_us)));
  }
  const Vec before = *gate.output();
  // The tracker places the palm 145 mm away for one frame (about 16 m/s).
  const FilterResult glitch = gate.Filter(t_us, SteadyPalm(t_us) + Vec(20, 143, 18));
  EXPECT_EQ(glitch.status, SampleStatus::kAccepted);
  EXPECT_TRUE(glitch.position_mm->isApprox(before));
  EXPECT_FALSE(gate.StartedNewSegment());
  for (int i = 0; i < 5; ++i) {
    t_us += kPeriod110FpsUs;
    EXPECT_TRUE(gate.Filter(t_us, SteadyPalm(t_us)).position_mm->isApprox(SteadyPalm(t_us)));
  }
  EXPECT_EQ(gate.rejected_too_fast(), 1u);
  EXPECT_EQ(gate.relocations(), 0u);
}

TEST(SpeedGateFilterTest, GlitchesUpToMaxRejectedFramesLongAreRemoved) {
  SpeedGateFilter gate(SpeedGateParams{3000, 3});
  const Vec rest(0, 200, 0);
  gate.Filter(0, rest);
  for (std::int64_t i = 1; i <= 3; ++i) {
    EXPECT_TRUE(
        gate.Filter(i * kPeriod110FpsUs, rest + Vec(0, 100, 0)).position_mm->isApprox(rest));
  }
  EXPECT_TRUE(gate.Filter(4 * kPeriod110FpsUs, rest + Vec(0.3, 0, 0))
                  .position_mm->isApprox(rest + Vec(0.3, 0, 0)));
  EXPECT_EQ(gate.rejected_too_fast(), 3u);
  EXPECT_EQ(gate.relocations(), 0u);
}

TEST(SpeedGateFilterTest, PersistentJumpIsAcceptedAfterMaxRejectedFrames) {
  for (const std::uint32_t max_rejected : {1u, 3u, 5u}) {
    SpeedGateFilter gate(SpeedGateParams{3000, max_rejected});
    const Vec rest(0, 200, 0), moved(200, 120, -200);  // 294 mm: > 3 m/s over 6 frames
    gate.Filter(0, rest);
    std::int64_t t_us = kPeriod110FpsUs;
    for (std::uint32_t i = 0; i < max_rejected; ++i, t_us += kPeriod110FpsUs) {
      EXPECT_TRUE(gate.Filter(t_us, moved).position_mm->isApprox(rest)) << max_rejected;
      EXPECT_FALSE(gate.StartedNewSegment());
    }
    EXPECT_TRUE(gate.Filter(t_us, moved).position_mm->isApprox(moved)) << max_rejected;
    EXPECT_TRUE(gate.StartedNewSegment());
    // The relocated position is the new reference: the hand goes on from there.
    t_us += kPeriod110FpsUs;
    EXPECT_TRUE(
        gate.Filter(t_us, moved + Vec(1, 0, 0)).position_mm->isApprox(moved + Vec(1, 0, 0)));
    EXPECT_FALSE(gate.StartedNewSegment());
    EXPECT_EQ(gate.rejected_too_fast(), max_rejected);
    EXPECT_EQ(gate.relocations(), 1u);
  }
}

TEST(SpeedGateFilterTest, FastMoveRejectedOnceIsAcceptedWhenItsAverageSpeedIsWithinTheLimit) {
  SpeedGateFilter gate(SpeedGateParams{3000, 3});
  gate.Filter(0, Vec(0, 200, 0));
  // 30 mm in one 110 fps frame is 3.3 m/s; held at the new place, it is 1.65 m/s over two.
  EXPECT_DOUBLE_EQ(gate.Filter(kPeriod110FpsUs, Vec(30, 200, 0)).position_mm->x(), 0);
  EXPECT_DOUBLE_EQ(gate.Filter(2 * kPeriod110FpsUs, Vec(30, 200, 0)).position_mm->x(), 30);
  EXPECT_EQ(gate.rejected_too_fast(), 1u);
  EXPECT_EQ(gate.relocations(), 0u);
}

TEST(SpeedGateFilterTest, NaNAndStaleSamplesAreRefusedWithoutCountingAsRejections) {
  SpeedGateFilter gate(SpeedGateParams{3000, 2});
  const Vec rest(0, 200, 0), far(0, 350, 0);
  gate.Filter(10'000, rest);
  EXPECT_TRUE(gate.Filter(20'000, far).position_mm->isApprox(rest));  // rejection 1
  EXPECT_EQ(gate.Filter(30'000, Vec(kNaN, 0, 0)).status, SampleStatus::kRejectedNotFinite);
  EXPECT_EQ(gate.Filter(20'000, far).status, SampleStatus::kSkippedStale);
  EXPECT_EQ(gate.Filter(15'000, rest).status, SampleStatus::kSkippedStale);
  EXPECT_EQ(gate.rejected_too_fast(), 1u);
  EXPECT_TRUE(gate.Filter(40'000, far).position_mm->isApprox(rest));  // rejection 2
  EXPECT_TRUE(gate.Filter(50'000, far).position_mm->isApprox(far));   // relocation
  EXPECT_EQ(gate.rejected_too_fast(), 2u);
  EXPECT_EQ(gate.relocations(), 1u);
  EXPECT_EQ(gate.counters().rejected_not_finite, 1u);
  EXPECT_EQ(gate.counters().skipped_stale, 2u);
  EXPECT_TRUE(gate.output()->allFinite());
}

TEST(SpeedGateFilterTest, SpeedIsMeasuredOverEachFramesOwnInterval) {
  // 40 mm in one frame: 1.5 m/s at 37 fps (accepted), 4.6 m/s at 115 fps (rejected).
  SpeedGateFilter slow_rate(SpeedGateParams{3000, 3});
  slow_rate.Filter(0, Vec(0, 200, 0));
  EXPECT_DOUBLE_EQ(slow_rate.Filter(27'027, Vec(40, 200, 0)).position_mm->x(), 40);
  SpeedGateFilter fast_rate(SpeedGateParams{3000, 3});
  fast_rate.Filter(0, Vec(0, 200, 0));
  EXPECT_DOUBLE_EQ(fast_rate.Filter(8'696, Vec(40, 200, 0)).position_mm->x(), 0);

  // A hand at 2.5 m/s while the frame rate switches between 37 and 115 fps passes unchanged.
  SpeedGateFilter gate(SpeedGateParams{3000, 3});
  const std::int64_t periods_us[] = {8'696, 27'027, 13'514, 9'009, 20'408};
  std::int64_t t_us = 0;
  for (int i = 0; i < 60; ++i) {
    t_us += periods_us[(i / 4) % 5];
    const Vec palm(2500 * static_cast<double>(t_us) * 1e-6, 200, 0);
    EXPECT_TRUE(gate.Filter(t_us, palm).position_mm->isApprox(palm)) << i;
  }
  EXPECT_EQ(gate.rejected_too_fast(), 0u);
}

TEST(SpeedGateFilterTest, ResetForgetsTheLastAcceptedPosition) {
  SpeedGateFilter gate(SpeedGateParams{3000, 3});
  gate.Filter(0, Vec(0, 200, 0));
  gate.Filter(10'000, Vec(0, 350, 0));  // rejected
  gate.Reset();
  // A hand re-acquired anywhere starts the gate there, without a rejection.
  EXPECT_TRUE(gate.Filter(20'000, Vec(100, 120, 50)).position_mm->isApprox(Vec(100, 120, 50)));
  EXPECT_FALSE(gate.StartedNewSegment());
  EXPECT_EQ(gate.rejected_too_fast(), 1u);
}

// ---- In the configured chain ----

config::FilterChainConfig GateChain(const char* order) {
  config::FilterChainConfig config;
  config.set_order(order);
  config.mutable_speed_gate()->set_max_speed_mm_s(3000);
  config.mutable_speed_gate()->set_max_rejected_frames(2);
  return config;
}

TEST(SpeedGateChainTest, IsAKnownStageAndFirstInTheDefaultOrder) {
  const FilterOrder order = ParseFilterOrder("speed_gate,lwlr", "hand.filters.order");
  EXPECT_TRUE(order.issues.empty());
  ASSERT_EQ(order.kinds.size(), 2u);
  EXPECT_EQ(order.kinds[0], FilterKind::kSpeedGate);
  EXPECT_EQ(config::FilterChainConfig().order().rfind("speed_gate,", 0), 0u);
  config::SpeedGateConfig gate;
  gate.set_max_speed_mm_s(1234);
  gate.set_max_rejected_frames(7);
  const SpeedGateParams params = ToParams(gate);
  EXPECT_EQ(params.max_speed_mm_s, 1234);
  EXPECT_EQ(params.max_rejected_frames, 7u);
  EXPECT_EQ(ToParams(config::SpeedGateConfig()).max_speed_mm_s, 3000);
  EXPECT_EQ(ToParams(config::SpeedGateConfig()).max_rejected_frames, 3u);
}

// The largest distance of a chain's output from the steady palm's path, over the 12 frames
// after a 145 mm one-frame glitch.
double WorstDeviationAfterGlitchMm(const char* order) {
  auto chain = MakeFilterChain(GateChain(order));
  std::int64_t t_us = 0;
  for (int i = 0; i < 20; ++i, t_us += kPeriod110FpsUs) chain->Filter(t_us, SteadyPalm(t_us));
  double worst_mm =
      (*chain->Filter(t_us, SteadyPalm(t_us) + Vec(0, 145, 0)).position_mm - SteadyPalm(t_us))
          .norm();
  for (int i = 0; i < 12; ++i) {
    t_us += kPeriod110FpsUs;
    const Vec out = *chain->Filter(t_us, SteadyPalm(t_us)).position_mm;
    worst_mm = std::max(worst_mm, (out - SteadyPalm(t_us)).norm());
  }
  return worst_mm;
}

TEST(SpeedGateChainTest, GlitchNeverReachesTheLaterStages) {
  // Gated, the LWLR only sees the held sample (one frame's travel, 1.8 mm, off the path).
  EXPECT_LT(WorstDeviationAfterGlitchMm("speed_gate,lwlr"), 2.0);
  EXPECT_GT(WorstDeviationAfterGlitchMm("lwlr"), 20.0);
}

TEST(SpeedGateChainTest, RelocationRestartsTheLaterStagesAtTheNewPosition) {
  auto chain = MakeFilterChain(GateChain("speed_gate,lwlr,deadband"));
  const Vec rest(0, 200, 0), moved(100, 160, 30);
  std::int64_t t_us = 0;
  for (int i = 0; i < 20; ++i, t_us += kPeriod110FpsUs) chain->Filter(t_us, rest);
  for (int i = 0; i < 2; ++i, t_us += kPeriod110FpsUs) {
    EXPECT_TRUE(chain->Filter(t_us, moved).position_mm->isApprox(rest));
  }
  // Accepted as a relocation: the LWLR and deadband start afresh there, so the output lands on
  // the new position at once and never passes it (a line fitted across the jump would).
  for (int i = 0; i < 12; ++i, t_us += kPeriod110FpsUs) {
    EXPECT_TRUE(chain->Filter(t_us, moved).position_mm->isApprox(moved)) << i;
  }
}

}  // namespace
}  // namespace handpick::hand
