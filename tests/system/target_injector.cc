#include "tests/system/target_injector.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "shared/dds/link_clock.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;

dds::ReaderOptions RobotOnly(const std::string& robot_id) {
  dds::ReaderOptions options;
  options.robot_id = robot_id;
  options.max_samples_per_take = 16;
  return options;
}

std::int64_t SteadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

const char* BadTargetName(BadTarget kind) {
  switch (kind) {
    case BadTarget::kNaN:
      return "nan";
    case BadTarget::kInfinite:
      return "inf";
    case BadTarget::kOutsideWorkspace:
      return "outside";
    case BadTarget::kWireVersion:
      return "wire-version";
    case BadTarget::kDuplicateSeq:
      return "duplicate-seq";
    case BadTarget::kStale:
      return "stale";
    case BadTarget::kWrongRobot:
      return "wrong-robot";
  }
  return "?";
}

TargetInjector::TargetInjector(const dds::DdsFlags& flags, double heartbeat_hz)
    : flags_(flags),
      heartbeat_period_(static_cast<std::int64_t>(1e6 / heartbeat_hz)),
      participant_(dds::MakeParticipant(flags)),
      target_writer_(participant_),
      command_writer_(participant_),
      status_reader_(participant_, RobotOnly(flags.robot_id)),
      joint_reader_(participant_, RobotOnly(flags.robot_id)),
      session_id_(static_cast<std::uint64_t>(dds::WallClockMicros())) {}

handpick_TargetPose TargetInjector::NextPose(bool hand_present) {
  auto pose = dds::MakeSample<handpick_TargetPose>(flags_.robot_id);
  pose.session_id = session_id_;
  pose.seq = ++target_seq_;
  pose.source_time_us = SteadyMicros();
  pose.capture_time_us = pose.send_time_us = dds::WallClockMicros();
  pose.capture_mono_us = pose.send_mono_us = dds::MonotonicMicros();
  pose.hand_present = hand_present;
  if (hand_present) pose.position_m = valid_position_m_;
  return pose;
}

void TargetInjector::WriteTarget(const handpick_TargetPose& pose) {
  const dds::Status written = target_writer_.Write(pose);
  if (!written.ok() && ++write_failures_ == 1) {
    std::fprintf(stderr, "target_injector: target not sent: %s\n", written.ToString().c_str());
  }
}

void TargetInjector::SendCommand(handpick_CommandKind kind) {
  auto command = dds::MakeSample<handpick_OperatorCommand>(flags_.robot_id);
  dds::SetText(command.station_id, "target-injector");
  command.session_id = session_id_;
  command.seq = ++command_seq_;
  command.kind = kind;
  command.time_us = dds::WallClockMicros();
  if (const dds::Status s = command_writer_.Write(command); !s.ok()) {
    std::fprintf(stderr, "target_injector: command not sent: %s\n", s.ToString().c_str());
  }
}

void TargetInjector::PollRobot() {
  if (const auto taken = status_reader_.Take(); taken.ok() && taken->latest() != nullptr) {
    status_ = *taken->latest();
    status_seen_ = true;
  }
  const auto taken = joint_reader_.Take();
  if (!taken.ok() || taken->latest() == nullptr) return;
  joint_state_ = *taken->latest();
  joints_seen_ = true;
  bool at_rest = status_.mode == handpick_MODE_PICKING_READY;
  for (const handpick_ServoState& joint : joint_state_.joints) {
    at_rest = at_rest && std::abs(joint.goal_rad - joint.position_rad) < 0.01 &&
              std::abs(joint.velocity_rad_s) < 0.05;
  }
  if (!at_rest) {
    at_rest_since_us_ = 0;
  } else if (at_rest_since_us_ == 0) {
    at_rest_since_us_ = SteadyMicros();
  }
}

bool TargetInjector::PumpUntil(const std::function<bool()>& done,
                               std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Not at once: the robot's target reader keeps only the latest sample, so a heartbeat right
  // behind a target sent just before would replace it unseen.
  auto next_heartbeat = std::chrono::steady_clock::now() + heartbeat_period_;
  while (std::chrono::steady_clock::now() < deadline) {
    PollRobot();
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= next_heartbeat) {
      WriteTarget(NextPose(false));
      next_heartbeat += heartbeat_period_;
    }
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

bool TargetInjector::Settled() const {
  // At rest for a while, not just in the joint state written before the mode command.
  constexpr std::int64_t kSettleUs = 500'000;
  return at_rest_since_us_ != 0 && SteadyMicros() - at_rest_since_us_ >= kSettleUs;
}

bool TargetInjector::BringToTracking(std::chrono::seconds timeout) {
  if (!PumpUntil([&] { return status_seen_ && joints_seen_; }, timeout)) {
    std::fprintf(stderr, "target_injector: robot '%s' not seen\n", flags_.robot_id.c_str());
    return false;
  }
  SendCommand(handpick_CMD_PICKING_READY_MODE);
  if (!PumpUntil([&] { return Settled(); }, timeout)) {
    std::fprintf(stderr, "target_injector: the arm did not settle in picking-ready\n");
    return false;
  }
  SendCommand(handpick_CMD_TRACKING_ON);
  if (!PumpUntil([&] { return status_.tracking_on; }, timeout)) {
    std::fprintf(stderr, "target_injector: tracking was not switched on\n");
    return false;
  }
  return true;
}

std::uint64_t TargetInjector::SendBad(BadTarget kind, std::chrono::milliseconds settle) {
  handpick_TargetPose pose = NextPose(true);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  switch (kind) {
    case BadTarget::kNaN:
      pose.position_m.x = kNaN;
      break;
    case BadTarget::kInfinite:
      pose.position_m.y = std::numeric_limits<double>::infinity();
      break;
    case BadTarget::kOutsideWorkspace:
      pose.position_m.z = 0.60;
      break;  // above max_height_m
    case BadTarget::kWireVersion:
      pose.wire_version = dds::kWireVersion + 1;
      break;
    case BadTarget::kDuplicateSeq:
      pose.seq = --target_seq_;
      break;  // = the last heartbeat
    case BadTarget::kStale:
      pose.source_time_us -= 5'000'000;
      break;  // 5 s behind
    case BadTarget::kWrongRobot:
      dds::SetText(pose.robot_id, flags_.robot_id + "-other");
      break;
  }
  WriteTarget(pose);
  const std::int64_t after_us =
      dds::WallClockMicros() +
      std::chrono::duration_cast<std::chrono::microseconds>(settle).count();
  PumpUntil([&] { return status_.time_us >= after_us; }, settle + 10s);
  return status_.targets_rejected;
}

void TargetInjector::StreamValid(std::chrono::milliseconds duration) {
  const auto end = std::chrono::steady_clock::now() + duration;
  while (std::chrono::steady_clock::now() < end) {
    WriteTarget(NextPose(true));
    std::this_thread::sleep_for(heartbeat_period_);
  }
}

}  // namespace handpick::system_testing
