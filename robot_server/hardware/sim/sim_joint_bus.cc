#include "robot_server/hardware/sim/sim_joint_bus.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "robot_server/hardware/sim/sim_bus_config_validation.h"

namespace handpick::hardware {
namespace {

constexpr double kMaxStepS = 0.01;        // integration step of Advance, seconds
constexpr double kGoalReachedRad = 1e-4;  // a stuck joint this close to its goal is not stalled
constexpr double kViscousLoadAtFullSpeed = 0.1;  // gearbox friction, fraction of stall torque

// Throws at start-up when the configuration cannot drive the model.
void RequireUsable(const config::ServoBusConfig& config) {
  const auto issues = ValidateSimJointBusConfig(config);
  if (issues.empty()) return;
  std::string text = "cannot build the simulated servo bus:";
  for (const auto& issue : issues) text += "\n  " + issue.field + ": " + issue.reason;
  throw std::invalid_argument(text);
}

}  // namespace

double SteadyClockSeconds() {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  return std::chrono::duration<double>(now).count();
}

SimJointBus::SimJointBus(const config::ServoBusConfig& config, const ArmGeometry& geometry,
                         Clock clock)
    : sim_(config.sim()),
      max_consecutive_failures_(config.max_consecutive_failures()),
      geometry_(geometry),
      clock_(std::move(clock)),
      rng_(config.sim().seed()),
      voltage_noise_(0.0, config.sim().voltage_noise_v()) {
  RequireUsable(config);
  masses_ = ArmMassesFrom(config);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto& servo = JointServoConfigOf(config, static_cast<Joint>(i));
    ModelJoint& joint = joints_[i];
    joint.spec = *FindServoModel(servo.model());
    joint.travel = TravelOf(joint.spec, servo);
    joint.truth.position_rad = std::clamp(0.0, joint.travel.min_rad, joint.travel.max_rad);
    joint.truth.temperature_c = sim_.ambient_c();
    joint.goal_rad = joint.truth.position_rad;
  }
  voltage_v_ = sim_.supply_voltage_v();
  if (clock_) last_clock_s_ = clock_();
}

void SimJointBus::SyncToClock() {
  if (!clock_) return;
  const double now_s = clock_();
  Advance(now_s - last_clock_s_);
  last_clock_s_ = now_s;
}

void SimJointBus::Advance(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0) return;
  while (dt_s > 0) {
    const double step_s = std::min(dt_s, kMaxStepS);
    Step(step_s);
    dt_s -= step_s;
  }
}

void SimJointBus::Step(double dt_s) {
  for (ModelJoint& joint : joints_) MoveJoint(joint, dt_s);
  UpdateLoadAndHeat(dt_s);
}

void SimJointBus::RefreshLoads() { UpdateLoadAndHeat(0.0); }

void SimJointBus::MoveJoint(ModelJoint& joint, double dt_s) const {
  SimJointTruth& truth = joint.truth;
  if (state_ != BusState::kTorqueOn || joint.faults.stuck) {
    truth.velocity_rad_s = 0;
    return;
  }
  const double error = joint.goal_rad - truth.position_rad;
  const double step = std::clamp(error, -joint.speed_rad_s * dt_s, joint.speed_rad_s * dt_s);
  truth.position_rad += step;
  truth.velocity_rad_s = step / dt_s;
}

void SimJointBus::UpdateLoadAndHeat(double dt_s) {
  std::array<double, kJointCount> positions{};
  for (std::size_t i = 0; i < kJointCount; ++i) positions[i] = joints_[i].truth.position_rad;
  const auto gravity_nm = GravityTorquesNm(geometry_, masses_, positions);
  double current_a = 0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    ModelJoint& joint = joints_[i];
    SimJointTruth& truth = joint.truth;
    const double error = joint.goal_rad - truth.position_rad;
    const bool stalled =
        state_ == BusState::kTorqueOn && joint.faults.stuck && std::abs(error) > kGoalReachedRad;
    double load = gravity_nm[i] / joint.spec.stall_torque_nm +
                  kViscousLoadAtFullSpeed * truth.velocity_rad_s / joint.spec.max_speed_rad_s;
    if (state_ != BusState::kTorqueOn) load = 0;
    if (stalled) load = std::copysign(1.0, error);
    truth.overloaded = stalled || std::abs(load) > 1.0;
    truth.load = std::clamp(load, -1.0, 1.0);
    const double settle_c = sim_.ambient_c() + sim_.full_load_rise_c() * truth.load * truth.load;
    const double blend = 1.0 - std::exp(-dt_s / sim_.thermal_time_constant_s());
    truth.temperature_c += (settle_c - truth.temperature_c) * blend;
    current_a += std::abs(truth.load) * joint.spec.stall_current_a;
  }
  voltage_v_ = sim_.supply_voltage_v() - sim_.supply_resistance_ohm() * current_a;
}

BusStatus SimJointBus::Configure() {
  SyncToClock();
  if (state_ != BusState::kUnconfigured) return BusStatus::kWrongState;
  for (const ModelJoint& joint : joints_) {
    if (joint.faults.unresponsive) return BusStatus::kNotFound;
  }
  feedback_ = JointFeedbacks{};
  for (ModelJoint& joint : joints_) joint.goal_rad = joint.truth.position_rad;
  state_ = BusState::kConfigured;
  return BusStatus::kOk;
}

BusStatus SimJointBus::SetTorque(bool on) {
  SyncToClock();
  const BusState from = on ? BusState::kConfigured : BusState::kTorqueOn;
  if (state_ != from) return BusStatus::kWrongState;
  // A servo holds where it is when torque comes on, as the real ones are told to.
  for (ModelJoint& joint : joints_) {
    joint.goal_rad = joint.truth.position_rad;
    joint.speed_rad_s = joint.spec.max_speed_rad_s;
  }
  state_ = on ? BusState::kTorqueOn : BusState::kConfigured;
  RefreshLoads();
  return BusStatus::kOk;
}

bool SimJointBus::GoalIsValid(const ModelJoint& joint, const JointGoal& goal) const {
  return std::isfinite(goal.position_rad) && std::isfinite(goal.speed_rad_s) &&
         goal.speed_rad_s >= 0 && goal.position_rad >= joint.travel.min_rad &&
         goal.position_rad <= joint.travel.max_rad;
}

BusStatus SimJointBus::WriteGoals(const JointGoals& goals) {
  SyncToClock();
  if (state_ != BusState::kTorqueOn) return BusStatus::kWrongState;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!GoalIsValid(joints_[i], goals[i])) return BusStatus::kInvalidArgument;
  }
  for (std::size_t i = 0; i < kJointCount; ++i) {
    ModelJoint& joint = joints_[i];
    feedback_[i].goal_rad = goals[i].position_rad;
    // A sync write gets no reply: an unresponsive servo silently misses it.
    if (joint.faults.unresponsive) continue;
    const double max_speed = joint.spec.max_speed_rad_s;
    joint.goal_rad = goals[i].position_rad;
    joint.speed_rad_s =
        goals[i].speed_rad_s == 0 ? max_speed : std::min(goals[i].speed_rad_s, max_speed);
  }
  return BusStatus::kOk;
}

std::uint8_t SimJointBus::ErrorBits(const ModelJoint& joint, double voltage_v) const {
  std::uint8_t bits = 0;
  if (joint.faults.overload || joint.truth.overloaded) bits |= kErrorOverload;
  if (joint.faults.overheat || joint.truth.temperature_c > sim_.overheat_c()) {
    bits |= kErrorOverheating;
  }
  if (voltage_v < sim_.min_voltage_v()) bits |= kErrorInputVoltage;
  return bits;
}

void SimJointBus::RecordFailure(JointFeedback& feedback, BusStatus status) {
  feedback.last_status = status;
  feedback.stale = true;
  feedback.consecutive_failures += 1;
  feedback.faulted = feedback.consecutive_failures >= max_consecutive_failures_;
  if (status == BusStatus::kTimeout) feedback.timeouts += 1;
  if (status == BusStatus::kCorrupt) feedback.corrupt_replies += 1;
}

BusStatus SimJointBus::ReadJoint(std::size_t index) {
  const ModelJoint& joint = joints_[index];
  JointFeedback& feedback = feedback_[index];
  if (joint.faults.unresponsive) {
    RecordFailure(feedback, BusStatus::kTimeout);
    return BusStatus::kTimeout;
  }
  if (joint.faults.corrupt_reply_probability > 0 &&
      unit_(rng_) < joint.faults.corrupt_reply_probability) {
    RecordFailure(feedback, BusStatus::kCorrupt);
    return BusStatus::kCorrupt;
  }
  feedback.position_rad = joint.truth.position_rad;
  feedback.velocity_rad_s = joint.truth.velocity_rad_s;
  feedback.load = joint.truth.load;
  feedback.temperature_c = joint.truth.temperature_c;
  feedback.voltage_v = voltage_v_ + voltage_noise_(rng_);
  feedback.error_bits = ErrorBits(joint, feedback.voltage_v);
  feedback.stale = false;
  feedback.consecutive_failures = 0;
  feedback.faulted = false;
  feedback.last_status = feedback.error_bits != 0 ? BusStatus::kServoError : BusStatus::kOk;
  if (feedback.error_bits != 0) feedback.servo_errors += 1;
  return feedback.last_status;
}

BusStatus SimJointBus::ReadStates(JointFeedbacks* feedback) {
  SyncToClock();
  if (state_ == BusState::kUnconfigured) return BusStatus::kWrongState;
  if (feedback == nullptr) return BusStatus::kInvalidArgument;
  BusStatus first_failure = BusStatus::kOk;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const BusStatus status = ReadJoint(i);
    if (first_failure == BusStatus::kOk) first_failure = status;
  }
  *feedback = feedback_;
  return first_failure;
}

void SimJointBus::Close() {
  SyncToClock();
  state_ = BusState::kUnconfigured;
  RefreshLoads();
}

void SimJointBus::SetJointFaults(Joint joint, const SimJointFaults& faults) {
  joints_[Index(joint)].faults = faults;
  RefreshLoads();
}

void SimJointBus::ClearFaults() {
  for (ModelJoint& joint : joints_) joint.faults = SimJointFaults{};
  RefreshLoads();
}

}  // namespace handpick::hardware
