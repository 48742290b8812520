// WriteGoals and ReadStates run in the control loop: they must not allocate, faults included.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/robot_server/hardware/sim_test_support.h"
#include "tests/support/allocation_counter.h"

namespace handpick::hardware {
namespace {

TEST(SimJointBusAllocationTest, ControlLoopCallsDoNotAllocate) {
  double now_s = 0;
  SimJointBus bus(testing::DefaultBusConfig(), ArmGeometry{}, [&now_s] { return now_s; });
  ASSERT_TRUE(testing::PowerUp(bus));
  bus.SetJointFaults(Joint::kElbow, {.corrupt_reply_probability = 0.5});
  bus.SetJointFaults(Joint::kShoulder, {.unresponsive = true});
  bus.SetJointFaults(Joint::kWristPitch, {.stuck = true});
  JointFeedbacks feedback{};
  JointGoals goals = testing::GoalsAt({0.2, 0.2, -0.2, 0.2});
  int failures = 0;
  const std::size_t before = handpick::testing::AllocationsOnThisThread();
  for (int i = 0; i < 1000; ++i) {
    now_s += 0.01;
    goals[0].position_rad = 0.001 * i;
    if (bus.WriteGoals(goals) != BusStatus::kOk) ++failures;
    if (bus.ReadStates(&feedback) == BusStatus::kOk) ++failures;  // faults make every read fail
  }
  const std::size_t allocations = handpick::testing::AllocationsOnThisThread() - before;
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(feedback[2].corrupt_replies, 0u);
}

void* volatile g_sink = nullptr;

TEST(SimJointBusAllocationTest, CounterSeesAllocations) {
  const std::size_t before = handpick::testing::AllocationsOnThisThread();
  g_sink = ::operator new(64);  // through a volatile so the pair cannot be elided
  ::operator delete(g_sink);
  EXPECT_GT(handpick::testing::AllocationsOnThisThread(), before);
}

}  // namespace
}  // namespace handpick::hardware
