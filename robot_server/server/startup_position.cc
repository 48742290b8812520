#include "robot_server/server/startup_position.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace handpick::robot {
namespace {

// The read reached the servos at all (else no joint's values are new).
bool Delivered(hardware::BusStatus status) {
  return status != hardware::BusStatus::kWrongState && status != hardware::BusStatus::kIoError;
}

}  // namespace

std::optional<kinematics::JointVector> ReadAgreedPositions(hardware::JointBusInterface& bus,
                                                           const StartupReadOptions& options,
                                                           hardware::JointFeedbacks* feedback) {
  std::array<std::optional<double>, kinematics::kJointCount> previous;
  std::array<bool, kinematics::kJointCount> agreed{};
  kinematics::JointVector start = kinematics::JointVector::Zero();
  for (int read = 0; read < options.max_reads; ++read) {
    if (!Delivered(bus.ReadStates(feedback))) continue;
    for (int j = 0; j < kinematics::kJointCount; ++j) {
      const hardware::JointFeedback& joint = (*feedback)[j];
      if (agreed[j] || joint.stale || !std::isfinite(joint.position_rad)) continue;
      agreed[j] = previous[j] && std::abs(joint.position_rad - *previous[j]) <= options.agree_rad;
      previous[j] = joint.position_rad;
      start[j] = joint.position_rad;
    }
    if (std::all_of(agreed.begin(), agreed.end(), [](bool a) { return a; })) return start;
  }
  return std::nullopt;
}

}  // namespace handpick::robot
