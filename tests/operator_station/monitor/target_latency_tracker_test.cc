#include "operator_station/monitor/target_latency_tracker.h"

#include <gtest/gtest.h>

namespace handpick::monitor {
namespace {

// The robot's figure: goal write minus capture, -1 when it has no clock exchange yet. The wall
// times are those of two machines whose clocks differ by 3 h: the tracker must not use them.
handpick_JointState State(std::uint64_t target_seq, std::int64_t capture_us,
                          std::int64_t write_us) {
  handpick_JointState s{};
  s.applied_target_seq = target_seq;
  s.applied_target_capture_time_us = capture_us + 10'800'000'000;
  s.goal_write_time_us = write_us;
  s.applied_target_latency_us = capture_us < 0 || write_us < 0 ? -1 : write_us - capture_us;
  return s;
}

TEST(TargetLatencyTracker, MeasuresEachNewTargetOnceFromTheFields) {
  TargetLatencyTracker tracker;
  EXPECT_FALSE(tracker.Observe(State(10, 1'000'000, 1'012'000)));  // joined mid-stream
  EXPECT_EQ(tracker.Observe(State(11, 2'000'000, 2'015'500)), 15.5);
  // The same target's goals rewritten next cycle: later, but not a new latency.
  EXPECT_FALSE(tracker.Observe(State(11, 2'000'000, 2'035'500)));
  EXPECT_EQ(tracker.Observe(State(13, 3'000'000, 3'008'000)), 8.0);  // 12 never applied
}

TEST(TargetLatencyTracker, ARestartedStationsSmallerSeqIsANewTarget) {
  TargetLatencyTracker tracker;
  (void)tracker.Observe(State(500, 1, 2));
  EXPECT_EQ(tracker.Observe(State(1, 5'000'000, 5'020'000)), 20.0);
}

TEST(TargetLatencyTracker, NoTargetOrAnUnmeasuredLatencyGivesNothing) {
  TargetLatencyTracker tracker;
  (void)tracker.Observe(State(0, 0, 0));
  EXPECT_FALSE(tracker.Observe(State(0, 0, 5)));       // still no target
  EXPECT_FALSE(tracker.Observe(State(1, -1, 5'000)));  // no clock exchange yet
  EXPECT_EQ(tracker.Observe(State(3, 5'000, 6'000)), 1.0);
}

}  // namespace
}  // namespace handpick::monitor
