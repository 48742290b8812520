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

}  // namespace handpick::hardware
