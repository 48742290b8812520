// WriteGoals and ReadStates run in the control loop: they must not allocate, faults included.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/hardware/sim_test_support.h"

namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  const std::size_t before = g_allocations.load();
  for (int i = 0; i < 1000; ++i) {
    now_s += 0.01;
    goals[0].position_rad = 0.001 * i;
    if (bus.WriteGoals(goals) != BusStatus::kOk) ++failures;
    if (bus.ReadStates(&feedback) == BusStatus::kOk) ++failures;  // faults make every read fail
  }
  const std::size_t allocations = g_allocations.load() - before;
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(feedback[2].corrupt_replies, 0u);
}

void* volatile g_sink = nullptr;

TEST(SimJointBusAllocationTest, CounterSeesAllocations) {
  const std::size_t before = g_allocations.load();
  g_sink = ::operator new(64);  // through a volatile so the pair cannot be elided
  ::operator delete(g_sink);
  EXPECT_GT(g_allocations.load(), before);
}

}  // namespace
}  // namespace handpick::hardware
