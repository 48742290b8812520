#include "tests/support/robot_observer.h"

#include <gtest/gtest.h>

#include "shared/dds/text_field.h"
#include "tests/support/dds_test_env.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;

// Deep enough that a 2 ms poll never loses joint states of a few robots at 50 Hz.
dds::ReaderOptions EveryRobot(std::size_t depth) {
  dds::ReaderOptions options;
  options.max_samples_per_take = depth;
  return options;
}

template <class T>
bool OfRobot(const T& sample, const std::string& robot_id) {
  return dds::TextOf(sample.robot_id) == robot_id;
}

// Also checks each sample as a station would: a real robot must never send one that the
// station and console drop as impossible (wire::CheckSample).
template <class Reader, class Sample>
void TakeInto(Reader& reader, std::vector<Sample>* into, wire::RefusedSamples* refused) {
  const auto taken = reader.Take();
  if (!taken.ok()) return;
  for (const Sample& sample : taken->samples) (void)refused->Admit(sample, 0);
  into->insert(into->end(), taken->samples.begin(), taken->samples.end());
}

}  // namespace

RobotObserver::RobotObserver(std::uint32_t domain)
    : participant_(dds::MakeParticipant(handpick::testing::LoopbackFlags(domain))),
      status_reader_(participant_, EveryRobot(64)),
      joint_reader_(participant_, EveryRobot(64)),
      fault_reader_(participant_, EveryRobot(64)),
      harvest_reader_(participant_, EveryRobot(64)),
      thread_(&RobotObserver::Record, this) {}

RobotObserver::~RobotObserver() {
  stop_ = true;
  thread_.join();
  EXPECT_EQ(refused_.count(), 0u) << "the robot sent samples a station drops as impossible, "
                                  << "latest: " << refused_.latest().text();
}

void RobotObserver::Record() {
  while (!stop_) {
    TakeAll();
    std::this_thread::sleep_for(2ms);
  }
}

void RobotObserver::TakeAll() {
  std::lock_guard lock(mutex_);
  TakeInto(status_reader_, &statuses_, &refused_);
  TakeInto(joint_reader_, &joint_states_, &refused_);
  TakeInto(fault_reader_, &faults_, &refused_);
  TakeInto(harvest_reader_, &harvest_events_, &refused_);
}

bool RobotObserver::PollUntil(const std::function<bool()>& ready,
                              std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    {
      std::lock_guard lock(mutex_);
      if (ready()) return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
}

std::optional<handpick_RobotStatus> RobotObserver::WaitForStatus(
    const std::string& robot_id, const StatusTest& test, std::chrono::milliseconds timeout) const {
  std::size_t latest = 0;
  {
    // Start at the latest status already received: older ones are history.
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < statuses_.size(); ++i) {
      if (OfRobot(statuses_[i], robot_id)) latest = i;
    }
  }
  return WaitForStatusFrom(robot_id, latest, test, timeout);
}

std::optional<handpick_RobotStatus> RobotObserver::WaitForStatusSince(
    const std::string& robot_id, std::int64_t since_us, const StatusTest& test,
    std::chrono::milliseconds timeout) const {
  return WaitForStatusFrom(
      robot_id, 0, [&](const handpick_RobotStatus& s) { return s.time_us >= since_us && test(s); },
      timeout);
}

std::optional<handpick_RobotStatus> RobotObserver::WaitForStatusFrom(
    const std::string& robot_id, std::size_t first, const StatusTest& test,
    std::chrono::milliseconds timeout) const {
  std::optional<handpick_RobotStatus> found;
  std::size_t scanned = first;
  PollUntil(
      [&] {
        for (; scanned < statuses_.size(); ++scanned) {
          if (OfRobot(statuses_[scanned], robot_id) && test(statuses_[scanned])) {
            found = statuses_[scanned];
            return true;
          }
        }
        return false;
      },
      timeout);
  return found;
}

template <class T, class Test>
std::optional<T> RobotObserver::WaitForFirst(const std::vector<T>& samples,
                                             const std::string& robot_id, const Test& test,
                                             std::chrono::milliseconds timeout) const {
  std::optional<T> found;
  PollUntil(
      [&] {
        for (const T& sample : samples) {
          if (OfRobot(sample, robot_id) && test(sample)) {
            found = sample;
            return true;
          }
        }
        return false;
      },
      timeout);
  return found;
}

std::optional<handpick_Fault> RobotObserver::WaitForFault(const std::string& robot_id,
                                                          std::int64_t since_us,
                                                          const FaultTest& test,
                                                          std::chrono::milliseconds timeout) const {
  return WaitForFirst(
      faults_, robot_id,
      [&](const handpick_Fault& fault) { return fault.time_us >= since_us && test(fault); },
      timeout);
}

std::optional<handpick_HarvestEvent> RobotObserver::WaitForHarvestEvent(
    const std::string& robot_id, const HarvestTest& test, std::chrono::milliseconds timeout) const {
  return WaitForFirst(harvest_events_, robot_id, test, timeout);
}

bool RobotObserver::WaitForJointStates(const std::string& robot_id, std::int64_t since_us,
                                       std::size_t count, std::chrono::milliseconds timeout) const {
  return PollUntil(
      [&] {
        std::size_t seen = 0;
        for (const handpick_JointState& state : joint_states_) {
          if (OfRobot(state, robot_id) && state.time_us >= since_us) ++seen;
        }
        return seen >= count;
      },
      timeout);
}

std::optional<handpick_RobotStatus> RobotObserver::LatestStatus(const std::string& robot_id) const {
  std::lock_guard lock(mutex_);
  for (auto it = statuses_.rbegin(); it != statuses_.rend(); ++it) {
    if (OfRobot(*it, robot_id)) return *it;
  }
  return std::nullopt;
}

std::vector<handpick_RobotStatus> RobotObserver::Statuses(const std::string& robot_id) const {
  std::lock_guard lock(mutex_);
  std::vector<handpick_RobotStatus> out;
  for (const auto& status : statuses_) {
    if (OfRobot(status, robot_id)) out.push_back(status);
  }
  return out;
}

std::vector<handpick_JointState> RobotObserver::JointStates(const std::string& robot_id,
                                                            std::int64_t from_us,
                                                            std::int64_t to_us) const {
  std::lock_guard lock(mutex_);
  std::vector<handpick_JointState> out;
  for (const auto& state : joint_states_) {
    if (OfRobot(state, robot_id) && state.time_us >= from_us && state.time_us < to_us) {
      out.push_back(state);
    }
  }
  return out;
}

std::vector<handpick_Fault> RobotObserver::Faults(const std::string& robot_id,
                                                  std::int64_t since_us) const {
  std::lock_guard lock(mutex_);
  std::vector<handpick_Fault> out;
  for (const auto& fault : faults_) {
    if (OfRobot(fault, robot_id) && fault.time_us >= since_us) out.push_back(fault);
  }
  return out;
}

}  // namespace handpick::system_testing
