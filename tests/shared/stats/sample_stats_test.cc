#include "shared/stats/sample_stats.h"

#include <gtest/gtest.h>

#include <limits>

namespace handpick::stats {
namespace {

TEST(SampleStats, NearestRankPercentilesOfOneToHundred) {
  SampleStats stats(1000);
  for (int i = 100; i >= 1; --i) stats.Add(i);
  const Summary s = stats.Summarize();
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.p50, 50);
  EXPECT_DOUBLE_EQ(s.p90, 90);
  EXPECT_DOUBLE_EQ(s.p99, 99);
  EXPECT_DOUBLE_EQ(s.max, 100);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
}

TEST(SampleStats, EmptyGivesZeros) {
  const Summary s = SampleStats(4).Summarize();
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.p99, 0);
}

TEST(SampleStats, NonFiniteSamplesAreIgnored) {
  SampleStats stats(4);
  stats.Add(std::numeric_limits<double>::quiet_NaN());
  stats.Add(std::numeric_limits<double>::infinity());
  stats.Add(2);
  EXPECT_EQ(stats.size(), 1u);
}

TEST(SampleStats, SamplesBeyondCapacityAreCountedNotKept) {
  SampleStats stats(2);
  for (int i = 0; i < 5; ++i) stats.Add(i);
  EXPECT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats.dropped(), 3u);
}

TEST(RecentSamples, SummarizesOnlyTheLastWindow) {
  RecentSamples recent(10);
  for (int i = 1; i <= 100; ++i) recent.Add(i);
  const Summary s = recent.Summarize();
  EXPECT_EQ(s.count, 10u);
  EXPECT_DOUBLE_EQ(s.min, 91);
  EXPECT_DOUBLE_EQ(s.max, 100);
  EXPECT_DOUBLE_EQ(s.p50, 95);
}

TEST(RecentSamples, PartlyFilledWindowUsesWhatItHas) {
  RecentSamples recent(10);
  recent.Add(3);
  recent.Add(1);
  EXPECT_EQ(recent.Summarize().count, 2u);
  EXPECT_DOUBLE_EQ(recent.Summarize().max, 3);
}

}  // namespace
}  // namespace handpick::stats
