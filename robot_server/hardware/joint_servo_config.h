// Which servo configuration belongs to which joint, shared by every joint bus backend.
#pragma once

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::hardware {

// The servo_bus entry of `joint` (waist, shoulder, elbow or wrist_pitch).
const config::JointServoConfig& JointServoConfigOf(const config::ServoBusConfig& bus, Joint joint);
// The same entry, to change (calibration, set-up).
config::JointServoConfig* MutableJointServoConfigOf(config::ServoBusConfig* bus, Joint joint);

}  // namespace handpick::hardware
