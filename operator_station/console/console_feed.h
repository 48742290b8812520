// The DDS readers behind a console: every topic of one robot and its stations, taken into
// preallocated buffers and applied to a ConsoleState. Own readers on the caller's participant,
// so the station's hand thread never waits for the console.
#pragma once

#include <cstdint>
#include <string>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "operator_station/console/console_state.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"

namespace handpick::console {

class ConsoleFeed {
 public:
  // `watcher`: read the watchers' copy of targets and telemetry (ConsoleOptions::watcher).
  ConsoleFeed(const dds::Participant& participant, const std::string& robot_id, bool watcher);

  // Applies everything that arrived since the last call to `state`; returns the samples taken.
  std::size_t Poll(ConsoleState& state, std::int64_t now_us);

 private:
  dds::Reader<handpick_HandFrameSample> hand_reader_;
  dds::Reader<handpick_TargetPose> target_reader_;
  dds::Reader<handpick_GestureEvent> gesture_reader_;
  dds::Reader<handpick_OperatorCommand> command_reader_;
  dds::Reader<handpick_JointState> joint_reader_;
  dds::Reader<handpick_RobotStatus> status_reader_;
  dds::Reader<handpick_HarvestEvent> harvest_reader_;
  dds::Reader<handpick_Fault> fault_reader_;
  dds::Reader<handpick_CameraStatus> camera_reader_;
};

}  // namespace handpick::console
