#include "operator_station/console/console_feed.h"

namespace handpick::console {
namespace {

template <class T>
dds::ReaderOptions For(const std::string& robot_id, std::size_t per_take, bool watcher) {
  constexpr dds::Role kRole = dds::TopicTraits<T>::kRole;
  return {.robot_id = robot_id,
          .max_samples_per_take = per_take,
          .qos = watcher ? dds::QosForWatcher(kRole) : dds::QosFor(kRole)};
}

// Takes every sample of `reader` and hands each to `apply`; returns how many.
template <class T, class Apply>
std::size_t TakeAll(dds::Reader<T>& reader, Apply&& apply) {
  std::size_t count = 0;
  for (int round = 0; round < 8; ++round) {  // bounded: a flood cannot keep the loop here
    const auto taken = reader.Take();
    if (!taken.ok() || taken->empty()) break;
    for (const T& sample : taken->samples) apply(sample);
    count += taken->samples.size();
  }
  return count;
}

}  // namespace

ConsoleFeed::ConsoleFeed(const dds::Participant& participant, const std::string& robot_id,
                         bool watcher)
    : hand_reader_(participant, For<handpick_HandFrameSample>(robot_id, 4, watcher)),
      target_reader_(participant, For<handpick_TargetPose>(robot_id, 4, watcher)),
      gesture_reader_(participant, For<handpick_GestureEvent>(robot_id, 16, watcher)),
      command_reader_(participant, For<handpick_OperatorCommand>(robot_id, 16, watcher)),
      joint_reader_(participant, For<handpick_JointState>(robot_id, 64, watcher)),
      status_reader_(participant, For<handpick_RobotStatus>(robot_id, 16, watcher)),
      harvest_reader_(participant, For<handpick_HarvestEvent>(robot_id, 16, watcher)),
      fault_reader_(participant, For<handpick_Fault>(robot_id, 16, watcher)),
      camera_reader_(participant, For<handpick_CameraStatus>(robot_id, 4, watcher)) {}

std::size_t ConsoleFeed::Poll(ConsoleState& state, std::int64_t now_us) {
  std::size_t count = 0;
  // The robot's samples are believed only when possible (ConsoleState::Believe shows why not).
  count += TakeAll(status_reader_, [&](const auto& s) {
    if (state.Believe(s, now_us)) state.OnRobotStatus(s, now_us);
  });
  count += TakeAll(joint_reader_, [&](const auto& s) {
    if (state.Believe(s, now_us)) state.OnJointState(s, now_us);
  });
  count += TakeAll(hand_reader_, [&](const auto& s) { state.OnHandFrame(s, now_us); });
  count += TakeAll(target_reader_, [&](const auto& s) { state.OnTarget(s, now_us); });
  count += TakeAll(gesture_reader_, [&](const auto& s) { state.OnGesture(s); });
  count += TakeAll(command_reader_, [&](const auto& s) { state.OnCommand(s); });
  count += TakeAll(harvest_reader_, [&](const auto& s) {
    if (state.Believe(s, now_us)) state.OnHarvestEvent(s);
  });
  count += TakeAll(fault_reader_, [&](const auto& s) {
    if (state.Believe(s, now_us)) state.OnFault(s);
  });
  count += TakeAll(camera_reader_, [&](const auto& s) {
    if (state.Believe(s, now_us)) state.OnCameraStatus(s, now_us);
  });
  return count;
}

}  // namespace handpick::console
