#include "robot_server/hardware/joint_servo_config.h"

namespace handpick::hardware {

const config::JointServoConfig& JointServoConfigOf(const config::ServoBusConfig& bus, Joint joint) {
  switch (joint) {
    case Joint::kWaist: return bus.waist();
    case Joint::kShoulder: return bus.shoulder();
    case Joint::kElbow: return bus.elbow();
    case Joint::kWristPitch: return bus.wrist_pitch();
  }
  return bus.waist();
}

config::JointServoConfig* MutableJointServoConfigOf(config::ServoBusConfig* bus, Joint joint) {
  switch (joint) {
    case Joint::kWaist:
      return bus->mutable_waist();
    case Joint::kShoulder:
      return bus->mutable_shoulder();
    case Joint::kElbow:
      return bus->mutable_elbow();
    case Joint::kWristPitch:
      return bus->mutable_wrist_pitch();
  }
  return bus->mutable_waist();
}

}  // namespace handpick::hardware
