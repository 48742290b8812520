// Static gravity torques on the arm's pitch joints: what each servo must hold at rest.
#pragma once

#include <array>

#include "handpick/config/arm.pb.h"
#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::hardware {

// Link lengths of the pitching chain (seed Table 1: a2, a3, a4 read as standard D-H).
struct ArmGeometry {
  double shoulder_to_elbow_m = 0.200;
  double elbow_to_wrist_m = 0.179;
  double wrist_to_tip_m = 0.140;
};

// Point and link masses carried by the pitch joints.
struct ArmMasses {
  double upper_arm_kg = 0;    // centred on the shoulder–elbow link
  double elbow_servo_kg = 0;  // at the elbow axis
  double forearm_kg = 0;      // centred on the elbow–wrist link
  double wrist_servo_kg = 0;  // at the wrist axis
  double hand_kg = 0;         // at hand_com_m from the wrist axis along the last link
  double hand_com_m = 0;
  double payload_kg = 0;  // a held fruit, at the tip
};

// Torque each joint must exert against gravity, N·m, positive in the joint's positive
// direction (positive pitch raises the link). Joint angles in rad; the waist carries none.
// Standard D-H: the shoulder angle is the upper arm's elevation, later angles are relative.
std::array<double, kJointCount> GravityTorquesNm(const ArmGeometry& geometry,
                                                 const ArmMasses& masses,
                                                 const std::array<double, kJointCount>& joint_rad);

// The pitching chain of `arm` (its shoulder, elbow and wrist link lengths).
ArmGeometry GeometryOf(const config::ArmConfig& arm);
// The masses of servo_bus.sim and of the elbow and wrist servos' models (no payload).
ArmMasses ArmMassesFrom(const config::ServoBusConfig& bus);

// The load each joint's servo reports at rest under gravity, a signed fraction of its stall
// torque as in JointFeedback::load: one model for the sim bus's arm, the virtual bus's emulated
// arm and the self-check's expectation. Cheap to copy; no allocation after construction.
class GravityLoadModel {
 public:
  // `bus` must have passed the load-time checks (known servo models).
  GravityLoadModel(const config::ServoBusConfig& bus, const ArmGeometry& geometry);

  std::array<double, kJointCount> Loads(const std::array<double, kJointCount>& joint_rad) const;

 private:
  ArmGeometry geometry_;
  ArmMasses masses_;
  std::array<double, kJointCount> stall_torque_nm_{};
};

}  // namespace handpick::hardware
