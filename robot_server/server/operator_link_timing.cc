#include "robot_server/server/operator_link_timing.h"

#include <algorithm>

namespace handpick::robot {

std::int64_t OperatorLinkTiming::AgeOf(const handpick_TargetPose& pose,
                                       std::int64_t now_mono_us) const {
  if (!has_session_ || pose.session_id != session_id_) return -1;
  if (pose.send_mono_us == 0 || pose.capture_mono_us == 0) return -1;
  std::int64_t age = 0;
  if (clock_.Estimate(now_mono_us).valid) {
    age = now_mono_us - clock_.ToOwn(pose.capture_mono_us);
  } else {
    const std::int64_t excess = clock_.OneWayExcessUs(pose.send_mono_us, now_mono_us);
    if (excess < 0) return -1;
    age = excess + (pose.send_mono_us - pose.capture_mono_us);
  }
  // Within the estimate's uncertainty a fresh target can come out a little negative.
  return std::max<std::int64_t>(age, 0);
}

bool OperatorLinkTiming::Learn(const handpick_TargetPose& pose, std::int64_t now_mono_us) {
  const bool new_session = !has_session_ || pose.session_id != session_id_;
  if (new_session) {
    has_session_ = true;
    session_id_ = pose.session_id;
    clock_.Reset();
    echo_station_mono_us_ = echo_receive_mono_us_ = 0;
  }
  if (pose.send_mono_us == 0) return new_session;
  if (pose.echo_robot_mono_us >= started_mono_us_) {
    clock_.AddExchange(pose.echo_robot_mono_us, pose.echo_receive_mono_us, pose.send_mono_us,
                       now_mono_us);
  }
  clock_.AddOneWay(pose.send_mono_us, now_mono_us);
  if (pose.send_mono_us >= echo_station_mono_us_) {
    echo_station_mono_us_ = pose.send_mono_us;
    echo_receive_mono_us_ = now_mono_us;
  }
  return new_session;
}

OperatorLinkTiming::Latency OperatorLinkTiming::HandToGoal(std::int64_t capture_mono_us,
                                                           std::int64_t goal_write_mono_us) const {
  const dds::LinkEstimate estimate = clock_.Estimate(goal_write_mono_us);
  if (!estimate.valid || capture_mono_us == 0) return {};
  return {std::max<std::int64_t>(goal_write_mono_us - clock_.ToOwn(capture_mono_us), 0),
          estimate.uncertainty_us};
}

void OperatorLinkTiming::FillEcho(std::int64_t now_mono_us, handpick_JointState* out) const {
  out->mono_us = now_mono_us;
  out->echo_station_mono_us = echo_station_mono_us_;
  out->echo_receive_mono_us = echo_receive_mono_us_;
}

}  // namespace handpick::robot
