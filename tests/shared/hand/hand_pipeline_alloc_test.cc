// The per-frame path allocates nothing: a counting global operator new watches 10,000
// Process() calls after warm-up, over hands, taps, losses and refused frames.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "shared/hand/hand_pipeline.h"
#include "tests/shared/hand/synthetic_hand.h"
#include "tests/support/allocation_counter.h"

namespace handpick::hand {
namespace {

// A varied stream: moving palm, taps, a lost hand, a new id, duplicates, NaN and glitches.
std::vector<HandFrame> Stream(std::size_t count) {
  std::vector<HandFrame> frames;
  std::int64_t t_us = 0;
  for (std::size_t i = 0; i < count; ++i) {
    t_us += (i % 50 < 25) ? 9'000 : 27'000;
    const double s = static_cast<double>(i) * 0.01;
    const double dip = (i % 40 < 6) ? 15.0 * std::sin(static_cast<double>(i % 40) * 0.5) : 0.0;
    std::optional<HandState> hand = testing::PalmDownHand(
        Eigen::Vector3d(90 * std::sin(s), 200 + 60 * std::cos(1.3 * s), 80 * std::sin(0.7 * s)),
        dip, static_cast<std::int32_t>(i / 700));
    hand->pinch_strength = (i % 300 < 20) ? 0.95 : 0.1;
    if (i % 500 == 499) hand.reset();
    if (i % 333 == 0 && hand) hand->palm_position_mm.x() = std::nan("");
    if (i % 211 == 5 && hand) hand->palm_position_mm.y() += 150;  // a glitch for the gate
    if (i % 97 == 0) t_us -= 9'000;                               // a stale frame now and then
    frames.push_back(testing::FrameAt(t_us, std::move(hand), static_cast<std::int64_t>(i)));
  }
  return frames;
}

TEST(HandPipelineAllocationTest, ProcessDoesNotAllocateAfterWarmUp) {
  config::HandPipelineConfig config;
  config.mutable_filters()->set_order("speed_gate,lwlr,one_euro,deadband");
  HandPipeline pipeline(config);
  const std::vector<HandFrame> frames = Stream(11'000);
  HandPipelineOutput out;
  for (std::size_t i = 0; i < 1'000; ++i) pipeline.Process(frames[i], &out);
  const std::size_t before = handpick::testing::AllocationsOnThisThread();
  for (std::size_t i = 1'000; i < 11'000; ++i) pipeline.Process(frames[i], &out);
  EXPECT_EQ(handpick::testing::AllocationsOnThisThread() - before, 0u);
  // The stream did exercise the paths that matter.
  EXPECT_GT(out.counters.skipped_frames, 50u);
  EXPECT_GT(out.counters.error_frames, 10u);
  EXPECT_GT(out.counters.hand_losses, 10u);
  EXPECT_GT(handpick::testing::AllocationsOnThisThread(), 0u)
      << "the counting operator new is in use";
}

}  // namespace
}  // namespace handpick::hand
