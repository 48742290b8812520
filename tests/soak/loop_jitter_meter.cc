#include "tests/soak/loop_jitter_meter.h"

#include <chrono>
#include <cmath>

#include "tests/support/dds_test_env.h"

namespace handpick::soak {
namespace {

dds::ReaderOptions OneRobot(const std::string& robot_id) {
  dds::ReaderOptions options;
  options.robot_id = robot_id;
  options.max_samples_per_take = 256;  // a 2 ms poll never falls behind a 1 kHz loop
  return options;
}

// Room for a 10-minute soak at 1 kHz, reserved once.
constexpr std::size_t kCapacity = 700'000;

}  // namespace

LoopJitterMeter::LoopJitterMeter(std::uint32_t domain, const std::string& robot_id,
                                 double nominal_period_us)
    : nominal_period_us_(nominal_period_us),
      participant_(dds::MakeParticipant(handpick::testing::LoopbackFlags(domain))),
      reader_(participant_, OneRobot(robot_id)),
      intervals_us_(kCapacity),
      deviations_us_(kCapacity),
      true_latency_ms_(kCapacity),
      thread_(&LoopJitterMeter::Collect, this) {}

LoopJitterMeter::~LoopJitterMeter() {
  stop_ = true;
  thread_.join();
}

void LoopJitterMeter::Collect() {
  while (!stop_) {
    const auto taken = reader_.Take();
    if (taken.ok()) {
      std::lock_guard lock(mutex_);
      for (const handpick_JointState& state : taken->samples) Add(state);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void LoopJitterMeter::Add(const handpick_JointState& state) {
  ++samples_;
  if (last_seq_ != 0 && state.seq == last_seq_ + 1) {
    const double interval = static_cast<double>(state.time_us - last_time_us_);
    intervals_us_.Add(interval);
    deviations_us_.Add(std::abs(interval - nominal_period_us_));
  } else if (last_seq_ != 0 && state.seq > last_seq_) {
    seq_gaps_ += state.seq - last_seq_ - 1;
  }
  last_seq_ = state.seq;
  last_time_us_ = state.time_us;
  if (state.applied_target_seq != last_applied_seq_ && state.applied_target_capture_mono_us != 0) {
    true_latency_ms_.Add(
        static_cast<double>(state.goal_write_mono_us - state.applied_target_capture_mono_us) /
        1000.0);
  }
  last_applied_seq_ = state.applied_target_seq;
}

void LoopJitterMeter::Reset() {
  std::lock_guard lock(mutex_);
  intervals_us_.Clear();
  deviations_us_.Clear();
  true_latency_ms_.Clear();
  samples_ = 0;
  seq_gaps_ = 0;
}

LoopTiming LoopJitterMeter::Summary() const {
  std::lock_guard lock(mutex_);
  return {intervals_us_.Summarize(), deviations_us_.Summarize(), samples_, seq_gaps_,
          true_latency_ms_.Summarize()};
}

}  // namespace handpick::soak
