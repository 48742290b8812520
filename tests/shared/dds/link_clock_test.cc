#include "shared/dds/link_clock.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <limits>

namespace handpick::dds {
namespace {

constexpr std::int64_t kMs = 1'000;
constexpr std::int64_t kSecond = 1'000'000;
// The peer's clock runs 10 min ahead of ours (its monotonic clock started elsewhere).
constexpr std::int64_t kOffset = 600 * kSecond;

// One exchange: we send at `own_send`, it takes `out` to arrive, the peer answers after
// `hold`, and the answer takes `back` to arrive.
void Exchange(LinkClock* clock, std::int64_t own_send, std::int64_t out, std::int64_t hold,
              std::int64_t back) {
  const std::int64_t t2 = own_send + out + kOffset;
  const std::int64_t t3 = t2 + hold;
  clock->AddExchange(own_send, t2, t3, own_send + out + hold + back);
}

TEST(LinkClockTest, ASymmetricExchangeGivesTheExactOffsetAndItsRoundTrip) {
  LinkClock clock;
  Exchange(&clock, 10 * kSecond, 5 * kMs, 17 * kMs, 5 * kMs);
  const LinkEstimate e = clock.Estimate(10 * kSecond + 27 * kMs);
  ASSERT_TRUE(e.valid);
  EXPECT_EQ(e.offset_us, kOffset);
  EXPECT_EQ(e.round_trip_us, 10 * kMs);  // the peer's hold is not the network's
  EXPECT_EQ(e.uncertainty_us, 5 * kMs);
  EXPECT_EQ(clock.ToOwn(kOffset + 42 * kSecond), 42 * kSecond);
}

// Wi-Fi is not symmetric: the error stays within the stated bound, whatever the split.
TEST(LinkClockTest, AnAsymmetricExchangeStaysWithinHalfTheRoundTrip) {
  LinkClock clock;
  Exchange(&clock, 10 * kSecond, 1 * kMs, 3 * kMs, 9 * kMs);
  const LinkEstimate e = clock.Estimate(10 * kSecond + 13 * kMs);
  ASSERT_TRUE(e.valid);
  EXPECT_EQ(e.offset_us - kOffset, -4 * kMs);
  EXPECT_LE(std::abs(e.offset_us - kOffset), e.uncertainty_us);
}

TEST(LinkClockTest, TheLeastQueuedExchangeOfTheWindowWins) {
  LinkClock clock(30 * kSecond);
  Exchange(&clock, 1 * kSecond, 40 * kMs, 1 * kMs, 80 * kMs);  // a buffered one first
  Exchange(&clock, 2 * kSecond, 2 * kMs, 1 * kMs, 2 * kMs);
  Exchange(&clock, 3 * kSecond, 300 * kMs, 1 * kMs, 10 * kMs);  // then a burst
  const LinkEstimate e = clock.Estimate(3 * kSecond + 311 * kMs);
  EXPECT_EQ(e.round_trip_us, 4 * kMs);
  EXPECT_EQ(e.offset_us, kOffset);
  EXPECT_EQ(clock.latest_round_trip_us(), 310 * kMs);
}

// The window lets the estimate follow the link and a drift: an exchange older than the window
// gives way to a newer, slower one.
TEST(LinkClockTest, AnExchangeOlderThanTheWindowIsForgotten) {
  LinkClock clock(10 * kSecond);
  Exchange(&clock, 1 * kSecond, 1 * kMs, 0, 1 * kMs);
  for (std::int64_t t = 2; t <= 25; ++t) Exchange(&clock, t * kSecond, 6 * kMs, 0, 6 * kMs);
  EXPECT_EQ(clock.Estimate(25 * kSecond).round_trip_us, 12 * kMs);
}

TEST(LinkClockTest, UncertaintyGrowsWithTheAgeOfTheExchangeForTheRateDrift) {
  LinkClock clock(60 * kSecond);
  Exchange(&clock, 1 * kSecond, 1 * kMs, 0, 1 * kMs);
  const std::int64_t fresh = clock.Estimate(1 * kSecond + 2 * kMs).uncertainty_us;
  const std::int64_t later = clock.Estimate(21 * kSecond + 2 * kMs).uncertainty_us;
  EXPECT_EQ(fresh, 1 * kMs);
  EXPECT_NEAR(later, 1 * kMs + 4 * kMs, 1);  // 200 ppm of 20 s
}

TEST(LinkClockTest, MissingOrImpossibleEchoesAreIgnored) {
  LinkClock clock;
  clock.AddExchange(0, 5, 6, 7);                  // no echo yet
  clock.AddExchange(1'000, 2'000, 3'000, 1'500);  // answered before it was asked
  // Hostile extremes: ignored before any arithmetic could overflow.
  clock.AddExchange(INT64_MAX, INT64_MIN, INT64_MAX, 1'000);
  clock.AddOneWay(INT64_MIN, 1'000);
  EXPECT_FALSE(clock.Estimate(10'000).valid);
  EXPECT_EQ(clock.latest_round_trip_us(), -1);
  EXPECT_EQ(clock.OneWayExcessUs(INT64_MAX, 1'000), -1);
}

// Before any exchange: how much longer than the fastest delivery a sample took, whatever the
// two clocks' offset (a burst after Wi-Fi buffering shows as its holding time).
TEST(LinkClockTest, OneWayExcessMeasuresAHeldSampleWithoutTheOffset) {
  LinkClock clock;
  EXPECT_EQ(clock.OneWayExcessUs(kOffset, 3 * kMs), -1);
  for (std::int64_t i = 1; i <= 5; ++i) {
    const std::int64_t peer_send = kOffset + i * 20 * kMs;
    clock.AddOneWay(peer_send, i * 20 * kMs + 3 * kMs);
  }
  const std::int64_t held_send = kOffset + 200 * kMs;
  EXPECT_EQ(clock.OneWayExcessUs(held_send, 200 * kMs + 3 * kMs + 1'500 * kMs), 1'500 * kMs);
  EXPECT_EQ(clock.OneWayExcessUs(held_send, 200 * kMs + 3 * kMs), 0);
}

TEST(LinkClockTest, ResetForgetsTheOldPeer) {
  LinkClock clock;
  Exchange(&clock, 1 * kSecond, 1 * kMs, 0, 1 * kMs);
  clock.AddOneWay(5, 10);
  clock.Reset();
  EXPECT_FALSE(clock.Estimate(2 * kSecond).valid);
  EXPECT_EQ(clock.OneWayExcessUs(5, 10), -1);
}

}  // namespace
}  // namespace handpick::dds
