#include "tests/security/secure_robot_watch.h"

#include <algorithm>
#include <cmath>

namespace handpick::security_testing {
namespace {

using namespace std::chrono_literals;

dds::ReaderOptions RobotOnly(const std::string& robot_id) {
  return {.robot_id = robot_id, .max_samples_per_take = 64};
}

template <class Sample>
std::vector<Sample> Since(const std::vector<Sample>& samples, std::int64_t since_us) {
  std::vector<Sample> recent;
  std::copy_if(samples.begin(), samples.end(), std::back_inserter(recent),
               [since_us](const Sample& s) { return s.time_us >= since_us; });
  return recent;
}

}  // namespace

SecureRobotWatch::SecureRobotWatch(const dds::DdsFlags& flags)
    : participant_(dds::MakeParticipant(flags)),
      status_reader_(participant_, RobotOnly(flags.robot_id)),
      joint_reader_(participant_, RobotOnly(flags.robot_id)),
      thread_(&SecureRobotWatch::Record, this) {}

SecureRobotWatch::~SecureRobotWatch() {
  stop_ = true;
  thread_.join();
}

void SecureRobotWatch::Record() {
  while (!stop_) {
    {
      std::lock_guard lock(mutex_);
      if (const auto taken = status_reader_.Take(); taken.ok()) {
        statuses_.insert(statuses_.end(), taken->samples.begin(), taken->samples.end());
      }
      if (const auto taken = joint_reader_.Take(); taken.ok()) {
        joint_states_.insert(joint_states_.end(), taken->samples.begin(), taken->samples.end());
      }
    }
    std::this_thread::sleep_for(5ms);
  }
}

std::optional<handpick_RobotStatus> SecureRobotWatch::WaitForStatus(
    const StatusTest& test, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    {
      std::lock_guard lock(mutex_);
      const auto found = std::find_if(statuses_.begin(), statuses_.end(), test);
      if (found != statuses_.end()) return *found;
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(10ms);
  }
}

std::vector<handpick_JointState> SecureRobotWatch::JointStatesSince(std::int64_t since_us) const {
  std::lock_guard lock(mutex_);
  return Since(joint_states_, since_us);
}

std::vector<handpick_RobotStatus> SecureRobotWatch::StatusesSince(std::int64_t since_us) const {
  std::lock_guard lock(mutex_);
  return Since(statuses_, since_us);
}

double MaxGoalChange(const std::vector<handpick_JointState>& states) {
  double change = 0;
  for (const handpick_JointState& state : states) {
    for (std::size_t j = 0; j < std::size(state.joints); ++j) {
      change =
          std::max(change, std::abs(state.joints[j].goal_rad - states.front().joints[j].goal_rad));
    }
  }
  return change;
}

}  // namespace handpick::security_testing
