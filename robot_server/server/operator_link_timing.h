// The robot's view of time on the operator link: how old each target is on the robot's own
// clock, whatever the station's clocks say, and the latency of the target behind the goals.
// The station's monotonic stamps are related to the robot's through the echo exchange
// (dds::LinkClock): offset within ±half the best round trip of the last 30 s. Before the first
// exchange of a session completes, the age is the delay beyond the fastest delivery seen (a
// lower bound, see LinkClock::OneWayExcessUs). No allocation; called from the control loop.
#pragma once

#include <cstdint>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/dds/link_clock.h"

namespace handpick::robot {

class OperatorLinkTiming {
 public:
  // `started_mono_us`: this process's start; an echo of an earlier robot process's stamp
  // (a station that still echoes the last run's joint state) is not an exchange.
  explicit OperatorLinkTiming(std::int64_t started_mono_us) : started_mono_us_(started_mono_us) {}

  // The age of `pose` on the robot's clock (capture on the station -> `now_mono_us`), never
  // negative, or -1 when nothing is known: another session than the one learnt from (a
  // restarted station has a new clock), or no stamps.
  std::int64_t AgeOf(const handpick_TargetPose& pose, std::int64_t now_mono_us) const;

  // Learns from a target the validator admitted (a refused one, perhaps hostile, must not
  // skew the estimate). True when it starts a new session: earlier stamps of the station no
  // longer relate to the robot's clock.
  bool Learn(const handpick_TargetPose& pose, std::int64_t now_mono_us);

  struct Latency {
    std::int64_t us = -1;  // -1: no estimate
    std::int64_t uncertainty_us = 0;
  };
  // Station capture (its clock) -> goal write (the robot's).
  Latency HandToGoal(std::int64_t capture_mono_us, std::int64_t goal_write_mono_us) const;

  // The echo of the newest target and the publication time, for the station's side of the
  // exchange.
  void FillEcho(std::int64_t now_mono_us, handpick_JointState* out) const;

 private:
  std::int64_t started_mono_us_;
  bool has_session_ = false;
  std::uint64_t session_id_ = 0;
  dds::LinkClock clock_;
  std::int64_t echo_station_mono_us_ = 0;
  std::int64_t echo_receive_mono_us_ = 0;
};

}  // namespace handpick::robot
