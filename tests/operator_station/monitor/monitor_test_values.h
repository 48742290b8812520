// The values monitor_test_publisher publishes, shared with the integration test that checks
// what handpick-monitor prints.
#pragma once

#include <chrono>
#include <cstdint>

namespace handpick::monitor::testing {

inline constexpr const char* kRobotId = "arm7";
// A robot whose only sample is one Fault written before any monitor joined: history only.
inline constexpr const char* kHistoryRobotId = "arm7-history";
inline constexpr std::uint32_t kFruitCount = 7;
inline constexpr std::int64_t kLastPickDurationUs = 4'250'000;
inline constexpr std::int64_t kPickDurationUs = 1'500'000;
inline constexpr double kGripperGoalRad = 0.7;
inline constexpr std::chrono::milliseconds kCyclePeriod{20};  // 50 Hz joint states
inline constexpr std::uint64_t kCyclesPerPick = 25;           // a pick every 0.5 s

inline double JointPosition(int joint) { return 0.1 * (joint + 1); }
// Servo feedback of each joint: 31, 33, 35, 37 degrees C; loads -20, -10, 0, +10 %.
inline double JointTemperatureC(int joint) { return 31.0 + 2 * joint; }
inline double JointLoadFraction(int joint) { return -0.2 + 0.1 * joint; }

// A new target every second cycle: cycles 0,1 -> 1; 2,3 -> 2; ...
inline std::uint64_t TargetSeqOfCycle(std::uint64_t cycle) { return cycle / 2 + 1; }

// End-to-end latency of target `seq` at its first goal write: 10, 20 or 30 ms. The repeat
// write one cycle later is 20 ms later, so counting it would show 30..50 ms.
inline std::int64_t LatencyUsOfTarget(std::uint64_t seq) {
  return 10'000 * static_cast<std::int64_t>(1 + seq % 3);
}

}  // namespace handpick::monitor::testing
