// The delay schedule of handpick-netem-delay: every delay within mean ± jitter, nothing
// released early, everything released late or at shutdown, and the capacity bound.
#include "tests/network/held_packet_queue.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace handpick::network_testing {
namespace {

constexpr std::int64_t kMs = 1000;

TEST(HeldPacketQueueTest, EveryPacketIsReleasedWithinMeanPlusMinusJitter) {
  HeldPacketQueue queue({.mean_ms = 30, .jitter_ms = 10, .seed = 7}, 16);
  std::vector<std::uint32_t> out;
  for (std::uint32_t id = 0; id < 2000; ++id) {
    const std::int64_t now = static_cast<std::int64_t>(id) * 100 * kMs;
    ASSERT_TRUE(queue.Hold(id, now));
    EXPECT_EQ(queue.PopDue(now + 20 * kMs - 1, &out), 0u) << "packet " << id << " left too early";
    const std::int64_t due = *queue.NextReleaseUs() - now;
    EXPECT_GE(due, 20 * kMs);
    EXPECT_LE(due, 40 * kMs);
    EXPECT_EQ(queue.PopDue(now + 40 * kMs, &out), 1u);
  }
  EXPECT_EQ(out.size(), 2000u);
  EXPECT_NEAR(queue.mean_delay_ms(), 30.0, 1.0);
  EXPECT_LE(queue.max_delay_ms(), 40.0);
  EXPECT_GT(queue.max_delay_ms(), 39.0) << "the delays do not spread over the jitter range";
}

TEST(HeldPacketQueueTest, PacketsLeaveInOrderOfTheirReleaseTimeSoJitterReorders) {
  HeldPacketQueue queue({.mean_ms = 30, .jitter_ms = 10, .seed = 3}, 64);
  for (std::uint32_t id = 0; id < 50; ++id) ASSERT_TRUE(queue.Hold(id, id * kMs));
  std::vector<std::uint32_t> out;
  EXPECT_EQ(queue.PopDue(200 * kMs, &out), 50u);
  EXPECT_FALSE(std::is_sorted(out.begin(), out.end()))
      << "1 ms apart with ±10 ms jitter, some packets must overtake others";
  EXPECT_FALSE(queue.NextReleaseUs().has_value());
}

// Buffering that builds up: the delay grows with time, yet every packet still leaves after
// the one before it (no gap a link deadline would see, no reordering).
TEST(HeldPacketQueueTest, ARampGrowsTheDelayWithoutReordering) {
  HeldPacketQueue queue({.mean_ms = 20, .jitter_ms = 0, .seed = 1, .ramp_ms_per_s = 100}, 4096);
  std::int64_t previous_release = 0;
  for (std::uint32_t id = 0; id < 800; ++id) {  // 8 s at 100 Hz
    const std::int64_t now = static_cast<std::int64_t>(id) * 10 * kMs;
    ASSERT_TRUE(queue.Hold(id, now));
    std::vector<std::uint32_t> out;
    const std::int64_t release = *queue.NextReleaseUs();
    queue.PopAll(&out);
    EXPECT_GT(release, previous_release) << "packet " << id;
    EXPECT_NEAR(static_cast<double>(release - now) / kMs, 20.0 + 0.1 * (now / kMs), 0.01);
    previous_release = release;
  }
  EXPECT_NEAR(queue.max_delay_ms(), 20.0 + 799.0, 0.01);
}

TEST(HeldPacketQueueTest, AFullQueueRefusesAndShutdownReleasesEverything) {
  HeldPacketQueue queue({.mean_ms = 30, .jitter_ms = 0, .seed = 1}, 3);
  EXPECT_TRUE(queue.Hold(1, 0));
  EXPECT_TRUE(queue.Hold(2, 0));
  EXPECT_TRUE(queue.Hold(3, 0));
  EXPECT_FALSE(queue.Hold(4, 0));
  EXPECT_EQ(*queue.NextReleaseUs(), 30 * kMs);
  std::vector<std::uint32_t> out;
  EXPECT_EQ(queue.PopAll(&out), 3u);
  EXPECT_EQ(queue.held(), 0u);
  EXPECT_EQ(queue.total_held(), 3u);
}

}  // namespace
}  // namespace handpick::network_testing
