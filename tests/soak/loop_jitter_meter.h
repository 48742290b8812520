// The robot's control-loop timing seen from outside: a DDS reader of one robot's JointState
// (published every periodic cycle when joint_state_rate_hz >= loop_rate_hz) that collects the
// intervals between consecutive samples' time_us on a background thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "handpick_robot.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/stats/sample_stats.h"

namespace handpick::soak {

struct LoopTiming {
  stats::Summary interval_us;   // between consecutive JointState time_us
  stats::Summary deviation_us;  // |interval - nominal period|
  std::uint64_t samples = 0;    // JointStates received
  std::uint64_t seq_gaps = 0;   // missing sequence numbers (lost or skipped samples)
  // Hand frame captured -> goal written, ms, per newly applied target, on the one
  // CLOCK_MONOTONIC every program of this machine shares: the true figure, without the
  // offset estimate the robot's own latency figure rests on.
  stats::Summary true_latency_ms;
};

class LoopJitterMeter {
 public:
  // Joins `domain` (loopback test profile) and starts collecting `robot_id`'s joint states.
  LoopJitterMeter(std::uint32_t domain, const std::string& robot_id, double nominal_period_us);
  ~LoopJitterMeter();
  LoopJitterMeter(const LoopJitterMeter&) = delete;
  LoopJitterMeter& operator=(const LoopJitterMeter&) = delete;

  // Intervals from now on only (e.g. after the warm-up).
  void Reset();
  LoopTiming Summary() const;

 private:
  void Collect();
  void Add(const handpick_JointState& state);

  double nominal_period_us_;
  dds::Participant participant_;
  dds::Reader<handpick_JointState> reader_;
  mutable std::mutex mutex_;
  stats::SampleStats intervals_us_;
  stats::SampleStats deviations_us_;
  stats::SampleStats true_latency_ms_;
  std::uint64_t last_applied_seq_ = 0;
  std::uint64_t samples_ = 0;
  std::uint64_t seq_gaps_ = 0;
  std::uint64_t last_seq_ = 0;
  std::int64_t last_time_us_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace handpick::soak
