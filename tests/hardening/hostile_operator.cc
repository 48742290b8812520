#include "tests/hardening/hostile_operator.h"

#include <cstdio>
#include <thread>

#include "shared/dds/link_clock.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"

namespace handpick::hardening {
namespace {

std::int64_t SteadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

HostileOperator::HostileOperator(const dds::DdsFlags& flags,
                                 std::chrono::milliseconds heartbeat_period)
    : flags_(flags),
      heartbeat_period_(heartbeat_period),
      participant_(dds::MakeParticipant(flags)),
      target_writer_(participant_),
      command_writer_(participant_),
      session_id_(static_cast<std::uint64_t>(dds::WallClockMicros())) {}

handpick_TargetPose HostileOperator::ValidTarget(const handpick_Vec3& position_m) {
  auto pose = Heartbeat();
  pose.hand_present = true;
  pose.position_m = position_m;
  pose.hand_frame_id = static_cast<std::int64_t>(seq_);
  return pose;
}

handpick_TargetPose HostileOperator::Heartbeat() {
  auto pose = dds::MakeSample<handpick_TargetPose>(flags_.robot_id);
  pose.session_id = session_id_;
  pose.seq = ++seq_;
  pose.source_time_us = SteadyMicros();
  pose.capture_time_us = pose.send_time_us = dds::WallClockMicros();
  pose.capture_mono_us = pose.send_mono_us = dds::MonotonicMicros();
  return pose;
}

void HostileOperator::Write(const handpick_TargetPose& pose) {
  if (const dds::Status written = target_writer_.Write(pose);
      !written.ok() && ++write_failures_ == 1) {
    std::fprintf(stderr, "hostile operator: target not sent: %s\n", written.ToString().c_str());
  }
}

void HostileOperator::SendThenHold(const handpick_TargetPose& pose,
                                   std::chrono::milliseconds settle) {
  Write(pose);
  std::this_thread::sleep_for(heartbeat_period_ / 2);
  Hold(settle);
}

void HostileOperator::Hold(std::chrono::milliseconds duration) { Repeat(duration, nullptr); }

void HostileOperator::Stream(const handpick_Vec3& position_m, std::chrono::milliseconds duration) {
  Repeat(duration, &position_m);
}

void HostileOperator::Repeat(std::chrono::milliseconds duration, const handpick_Vec3* position_m) {
  const auto end = std::chrono::steady_clock::now() + duration;
  while (std::chrono::steady_clock::now() < end) {
    Write(position_m ? ValidTarget(*position_m) : Heartbeat());
    std::this_thread::sleep_for(heartbeat_period_);
  }
}

void HostileOperator::Rearm() {
  auto command = dds::MakeSample<handpick_OperatorCommand>(flags_.robot_id);
  command.session_id = session_id_;
  command.seq = ++command_seq_;
  command.kind = handpick_CMD_REARM;
  command.time_us = dds::WallClockMicros();
  if (!command_writer_.Write(command).ok()) ++write_failures_;
}

}  // namespace handpick::hardening
