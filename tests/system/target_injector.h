// A hostile-or-broken operator for system tests: drives a robot into picking-ready with
// tracking on through the real command and target writers, keeps its link alive with
// hand-less heartbeats, then sends one malformed target of each kind and finally a valid one,
// reporting on stdout what the robot's status said after each (targets_rejected).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/dds/writer.h"

namespace handpick::system_testing {

// The malformed targets, in the order they are sent.
enum class BadTarget {
  kNaN,
  kInfinite,
  kOutsideWorkspace,
  kWireVersion,
  kDuplicateSeq,
  kStale,
  kWrongRobot
};
inline constexpr BadTarget kBadTargets[] = {
    BadTarget::kNaN,         BadTarget::kInfinite,     BadTarget::kOutsideWorkspace,
    BadTarget::kWireVersion, BadTarget::kDuplicateSeq, BadTarget::kStale,
    BadTarget::kWrongRobot};
// "nan", "inf", "outside", "wire-version", "duplicate-seq", "stale", "wrong-robot".
const char* BadTargetName(BadTarget kind);

// Inside the default workspace, 0.12 m from the ready point: a target the arm visibly follows.
inline constexpr handpick_Vec3 kValidPositionM = {0.10, 0.30, 0.15};

class TargetInjector {
 public:
  // `heartbeat_hz`: rate of the hand-less targets that keep the robot's link up.
  TargetInjector(const dds::DdsFlags& flags, double heartbeat_hz);

  // Picking-ready, settled, tracking on; false (with a message on stderr) on timeout.
  bool BringToTracking(std::chrono::seconds timeout);
  // Sends one `kind` target, then keeps the link up for `settle`; the robot's
  // targets_rejected from a status stamped at least `settle` later.
  std::uint64_t SendBad(BadTarget kind, std::chrono::milliseconds settle);
  // Streams a valid target at `valid_position_m` for `duration` (the arm should follow it).
  void StreamValid(std::chrono::milliseconds duration);
  // Where the valid targets are (kValidPositionM unless set).
  void set_valid_position(const handpick_Vec3& position_m) { valid_position_m_ = position_m; }

 private:
  handpick_TargetPose NextPose(bool hand_present);
  // Writes `pose`; reports the first failed write on stderr.
  void WriteTarget(const handpick_TargetPose& pose);
  void SendCommand(handpick_CommandKind kind);
  // Heartbeats at the configured rate, polling the robot, until `done` or `timeout`.
  bool PumpUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout);
  void PollRobot();
  // In picking-ready with every joint at its goal and still for half a second.
  bool Settled() const;

  dds::DdsFlags flags_;
  std::chrono::microseconds heartbeat_period_;
  dds::Participant participant_;
  dds::Writer<handpick_TargetPose> target_writer_;
  dds::Writer<handpick_OperatorCommand> command_writer_;
  dds::Reader<handpick_RobotStatus> status_reader_;
  dds::Reader<handpick_JointState> joint_reader_;
  handpick_RobotStatus status_{};
  handpick_JointState joint_state_{};
  bool status_seen_ = false;
  bool joints_seen_ = false;
  std::int64_t at_rest_since_us_ = 0;  // steady clock; 0 = moving or not in picking-ready
  std::uint64_t session_id_ = 0;
  std::uint64_t command_seq_ = 0;
  std::uint64_t target_seq_ = 0;
  std::uint64_t write_failures_ = 0;
  handpick_Vec3 valid_position_m_ = kValidPositionM;
};

}  // namespace handpick::system_testing
