// An operator station for hardening tests that sends the robot what a real station never
// would: one target with a hostile value in one field, between hand-less heartbeats that keep
// the robot's link to the operator alive. Takes over from a TargetInjector that has already
// brought the robot into tracking (a newer session, so the robot follows this one).
#pragma once

#include <chrono>
#include <cstdint>

#include "handpick_operator.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/participant.h"
#include "shared/dds/writer.h"
#include "tests/hardening/wire_numeric_fields.h"

namespace handpick::hardening {

class HostileOperator {
 public:
  HostileOperator(const dds::DdsFlags& flags, std::chrono::milliseconds heartbeat_period);

  // A target the robot accepts (inside the default workspace, the session's next seq).
  handpick_TargetPose ValidTarget(const handpick_Vec3& position_m);
  // Writes `pose`, then heartbeats for `settle` (the first only after a robot cycle, so the
  // robot's keep-last target reader cannot replace `pose` by it unseen).
  void SendThenHold(const handpick_TargetPose& pose, std::chrono::milliseconds settle);
  // Valid targets at `position_m` every heartbeat period for `duration` (a hand held there).
  void Stream(const handpick_Vec3& position_m, std::chrono::milliseconds duration);
  // Hand-less heartbeats for `duration`.
  void Hold(std::chrono::milliseconds duration);
  // Re-arms tracking after the robot saw this operator's link lost (CMD_REARM of its session).
  void Rearm();

 private:
  handpick_TargetPose Heartbeat();
  // Heartbeats, or targets at `*position_m` when given, for `duration`.
  void Repeat(std::chrono::milliseconds duration, const handpick_Vec3* position_m);
  void Write(const handpick_TargetPose& pose);

  dds::DdsFlags flags_;
  std::chrono::milliseconds heartbeat_period_;
  dds::Participant participant_;
  dds::Writer<handpick_TargetPose> target_writer_;
  dds::Writer<handpick_OperatorCommand> command_writer_;
  std::uint64_t session_id_ = 0;
  std::uint64_t seq_ = 0;
  std::uint64_t command_seq_ = 0;
  std::uint64_t write_failures_ = 0;
};

}  // namespace handpick::hardening
