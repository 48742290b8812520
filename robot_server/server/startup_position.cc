#include "robot_server/server/startup_position.h"

#include <cmath>

namespace handpick::robot {
namespace {

// Every joint answered with a fresh value.
bool Complete(hardware::BusStatus status, const hardware::JointFeedbacks& feedback) {
  if (status != hardware::BusStatus::kOk) return false;
  for (const hardware::JointFeedback& joint : feedback) {
    if (joint.stale || !std::isfinite(joint.position_rad)) return false;
  }
  return true;
}

kinematics::JointVector Positions(const hardware::JointFeedbacks& feedback) {
  kinematics::JointVector joints;
  for (int j = 0; j < kinematics::kJointCount; ++j) joints[j] = feedback[j].position_rad;
  return joints;
}

}  // namespace

std::optional<kinematics::JointVector> ReadAgreedPositions(hardware::JointBusInterface& bus,
                                                           const StartupReadOptions& options,
                                                           hardware::JointFeedbacks* feedback) {
  kinematics::JointVector previous = kinematics::JointVector::Zero();
  bool have_previous = false;
  for (int read = 0; read < options.max_reads; ++read) {
    const hardware::BusStatus status = bus.ReadStates(feedback);
    if (!Complete(status, *feedback)) {
      have_previous = false;
      continue;
    }
    const kinematics::JointVector current = Positions(*feedback);
    if (have_previous && (current - previous).cwiseAbs().maxCoeff() <= options.agree_rad) {
      return current;
    }
    previous = current;
    have_previous = true;
  }
  return std::nullopt;
}

}  // namespace handpick::robot
