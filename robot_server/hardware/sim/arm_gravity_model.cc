#include "robot_server/hardware/sim/arm_gravity_model.h"

#include <cmath>

#include "robot_server/hardware/joint_servo_config.h"
#include "robot_server/hardware/sim/servo_model.h"

namespace handpick::hardware {
namespace {

constexpr double kGravity = 9.80665;  // m/s²

// One mass, its horizontal distance from the shoulder axis, and the outermost pitch joint
// that carries it (1 = shoulder, 2 = elbow, 3 = wrist; the joints inside it carry it too).
struct PlacedMass {
  double kg;
  double x_m;
  int carried_by_up_to;
};

}  // namespace

std::array<double, kJointCount> GravityTorquesNm(const ArmGeometry& geometry,
                                                 const ArmMasses& masses,
                                                 const std::array<double, kJointCount>& joint_rad) {
  const double upper = joint_rad[1];
  const double fore = upper + joint_rad[2];
  const double hand = fore + joint_rad[3];
  const double elbow_x = geometry.shoulder_to_elbow_m * std::cos(upper);
  const double wrist_x = elbow_x + geometry.elbow_to_wrist_m * std::cos(fore);
  const double tip_x = wrist_x + geometry.wrist_to_tip_m * std::cos(hand);
  const std::array<PlacedMass, 6> placed = {{
      {masses.upper_arm_kg, 0.5 * elbow_x, 1},
      {masses.elbow_servo_kg, elbow_x, 1},
      {masses.forearm_kg, elbow_x + 0.5 * geometry.elbow_to_wrist_m * std::cos(fore), 2},
      {masses.wrist_servo_kg, wrist_x, 2},
      {masses.hand_kg, wrist_x + masses.hand_com_m * std::cos(hand), 3},
      {masses.payload_kg, tip_x, 3},
  }};
  const std::array<double, kJointCount> axis_x = {0.0, 0.0, elbow_x, wrist_x};
  std::array<double, kJointCount> torque{};
  for (const auto& mass : placed) {
    for (int joint = 1; joint <= mass.carried_by_up_to; ++joint) {
      torque[joint] += kGravity * mass.kg * (mass.x_m - axis_x[joint]);
    }
  }
  return torque;
}

ArmGeometry GeometryOf(const config::ArmConfig& arm) {
  return {arm.shoulder().a_m(), arm.elbow().a_m(), arm.wrist_pitch().a_m()};
}

ArmMasses ArmMassesFrom(const config::ServoBusConfig& bus) {
  const auto& sim = bus.sim();
  ArmMasses masses;
  masses.upper_arm_kg = sim.upper_arm_mass_kg();
  masses.elbow_servo_kg = FindServoModel(bus.elbow().model()).value_or(ServoModelSpec{}).mass_kg;
  masses.forearm_kg = sim.forearm_mass_kg();
  masses.wrist_servo_kg =
      FindServoModel(bus.wrist_pitch().model()).value_or(ServoModelSpec{}).mass_kg;
  masses.hand_kg = sim.hand_mass_kg();
  masses.hand_com_m = sim.hand_com_m();
  return masses;
}

GravityLoadModel::GravityLoadModel(const config::ServoBusConfig& bus, const ArmGeometry& geometry)
    : geometry_(geometry), masses_(ArmMassesFrom(bus)) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto spec = FindServoModel(JointServoConfigOf(bus, static_cast<Joint>(i)).model());
    stall_torque_nm_[i] = spec ? spec->stall_torque_nm : 0;
  }
}

std::array<double, kJointCount> GravityLoadModel::Loads(
    const std::array<double, kJointCount>& joint_rad) const {
  std::array<double, kJointCount> loads = GravityTorquesNm(geometry_, masses_, joint_rad);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    loads[i] = stall_torque_nm_[i] > 0 ? loads[i] / stall_torque_nm_[i] : 0;
  }
  return loads;
}

}  // namespace handpick::hardware
