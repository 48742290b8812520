// An in-process model of the arm's four Dynamixel servos behind JointBusInterface: the
// production backend when no hardware is attached, and the test bench for fault handling.
//
// Same lifecycle and argument rules as the serial backend. The model moves each joint toward
// its goal at the goal's speed (capped at the model's no-load speed), derives the load from
// gravity on the seed's links, heats each servo with load² (first order, toward ambient), sags
// the supply voltage with the total current, and reports error bits the way a servo would.
// Faults are injected per joint through SetJointFaults(). Time comes either from Advance()
// (clock mode "manual", deterministic) or from a clock read on every call ("steady").
// Not thread-safe: one control thread owns it.
#pragma once

#include <array>
#include <functional>
#include <random>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/joint_bus_interface.h"
#include "robot_server/hardware/sim/arm_gravity_model.h"
#include "robot_server/hardware/sim/servo_model.h"

namespace handpick::hardware {

// Faults that can be switched on for one simulated servo.
struct SimJointFaults {
  bool unresponsive = false;             // the servo stops answering: reads time out
  double corrupt_reply_probability = 0;  // chance (0–1) that one read's reply is garbled
  bool overload = false;                 // the servo reports the overload error bit
  bool overheat = false;                 // the servo reports the overheating error bit
  bool stuck = false;                    // the joint is blocked: it stalls instead of moving
};

// The modelled truth of one joint, regardless of what the last read reported.
struct SimJointTruth {
  double position_rad = 0;
  double velocity_rad_s = 0;
  double load = 0;  // signed fraction of stall torque, -1 … 1
  double temperature_c = 0;
  bool overloaded = false;  // stalled, or gravity beyond the stall torque
};

class SimJointBus final : public JointBusInterface {
 public:
  // Monotonic time in seconds; empty = manual mode (only Advance() moves time).
  using Clock = std::function<double()>;

  // Throws std::invalid_argument naming the field when `config` is unusable (see
  // ValidateSimJointBusConfig); a start-up error only.
  SimJointBus(const config::ServoBusConfig& config, const ArmGeometry& geometry, Clock clock = {});

  BusStatus Configure() override;
  BusStatus SetTorque(bool on) override;
  BusStatus WriteGoals(const JointGoals& goals) override;
  BusStatus ReadStates(JointFeedbacks* feedback) override;
  void Close() override;
  BusState state() const override { return state_; }
  std::string_view name() const override { return "sim"; }

  // Moves the model forward by dt_s seconds (ignored unless finite and positive).
  void Advance(double dt_s);
  // Replaces the injected faults of one joint.
  void SetJointFaults(Joint joint, const SimJointFaults& faults);
  // Removes every injected fault.
  void ClearFaults();
  // Mass held by the gripper (a fruit), kilograms.
  void SetPayloadMassKg(double kg) {
    masses_.payload_kg = kg;
    RefreshLoads();
  }
  // The modelled state of one joint.
  const SimJointTruth& truth(Joint joint) const { return joints_[Index(joint)].truth; }
  // The modelled supply voltage without measurement noise, volts.
  double supply_voltage_v() const { return voltage_v_; }
  // The joint-angle range a goal must stay inside, radians.
  JointTravel travel(Joint joint) const { return joints_[Index(joint)].travel; }

 private:
  struct ModelJoint {
    ServoModelSpec spec;
    JointTravel travel;
    SimJointTruth truth;
    double goal_rad = 0;
    double speed_rad_s = 0;  // effective speed toward the goal
    SimJointFaults faults;
  };

  static constexpr std::size_t Index(Joint joint) { return static_cast<std::size_t>(joint); }
  void SyncToClock();
  void Step(double dt_s);
  // Recomputes loads for the current pose and torque state without moving time.
  void RefreshLoads();
  void MoveJoint(ModelJoint& joint, double dt_s) const;
  void UpdateLoadAndHeat(double dt_s);
  bool GoalIsValid(const ModelJoint& joint, const JointGoal& goal) const;
  std::uint8_t ErrorBits(const ModelJoint& joint, double voltage_v) const;
  BusStatus ReadJoint(std::size_t index);
  void RecordFailure(JointFeedback& feedback, BusStatus status);

  config::SimBusConfig sim_;
  std::uint32_t max_consecutive_failures_;
  ArmGeometry geometry_;
  ArmMasses masses_;
  Clock clock_;
  double last_clock_s_ = 0;
  BusState state_ = BusState::kUnconfigured;
  std::array<ModelJoint, kJointCount> joints_;
  JointFeedbacks feedback_{};
  double voltage_v_ = 0;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::normal_distribution<double> voltage_noise_;
};

// The steady (monotonic) clock in seconds, for SimJointBus in clock mode "steady".
double SteadyClockSeconds();

}  // namespace handpick::hardware
