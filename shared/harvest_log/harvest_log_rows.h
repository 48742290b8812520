// The rows of the harvest log (harvest_log_db.h): one per pick, one per station session, one
// per fault. Fixed-size, so building and queueing one in the control loop never allocates.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace handpick::harvest_log {

// The servos whose peaks a pick row keeps: the four arm joints, then wrist twist and gripper.
inline constexpr std::size_t kServoCount = 6;
// The joints that position the gripper (waist, shoulder, elbow, wrist pitch).
inline constexpr std::size_t kArmJointCount = 4;
// The timed steps of a pick, in order (seed §2.8.2): grip, cut, twist, retreat, to basket,
// release, return.
inline constexpr std::size_t kPhaseCount = 7;
std::string_view PhaseColumn(std::size_t phase);  // "grip_ms", "cut_ms" ...

using Text32 = std::array<char, 32>;
using Text64 = std::array<char, 64>;
using Text96 = std::array<char, 96>;

inline std::string_view View(const Text32& t) { return t.data(); }
inline std::string_view View(const Text64& t) { return t.data(); }
inline std::string_view View(const Text96& t) { return t.data(); }

struct PickRow {
  Text32 robot_id{};
  std::uint64_t session_id = 0;  // the station session served, 0 for none
  Text32 station_id{};           // that session's station and operator; empty when unknown
  Text32 operator_name{};
  std::uint32_t pick_number = 0;
  std::int64_t start_us = 0;  // robot wall clock
  std::int64_t end_us = 0;
  Text32 outcome{};  // the IDL name: "OUTCOME_COMPLETED", "OUTCOME_ABORTED" ...
  Text64 reason{};   // why it did not complete; empty when it did
  // Where the arm was sent when the pick began: the joint goals it held (the IK solution of the
  // last target) and the gripper point they give in the arm's base frame. Unknown for a pick
  // whose start the log did not see, or when the builder has no arm model.
  bool joints_known = false;
  std::array<double, kArmJointCount> joint_goals_rad{};
  bool target_known = false;
  std::array<double, 3> target_m{};            // x forward, y left, z up
  std::array<double, kPhaseCount> phase_ms{};  // 0 for a phase not reached
  double cutter_on_ms = 0;
  std::array<double, kServoCount> peak_load{};  // |load| fraction of the servo's torque
  std::array<double, kServoCount> peak_temperature_c{};
  std::uint32_t faults = 0;  // faults raised during the pick
};

struct SessionRow {
  Text32 robot_id{};
  std::uint64_t session_id = 0;
  std::int64_t start_us = 0;           // first sample of the session the log saw
  std::int64_t end_us = 0;             // last one so far
  std::uint32_t picks = 0;             // completed
  std::uint32_t aborted = 0;           // aborted, timed out or interrupted
  double tracking_s = 0;               // with tracking on and no pick running
  double picking_s = 0;                // picks running
  std::uint64_t targets_rejected = 0;  // refused by the robot's intake during the session
  std::uint64_t targets_late = 0;      // of those, older than the maximum target age
  double longest_link_gap_ms = 0;      // longest time the operator link was not OK
  std::uint32_t faults = 0;
};

struct FaultRow {
  Text32 robot_id{};
  std::uint64_t session_id = 0;
  std::uint64_t seq = 0;  // the robot's fault counter
  std::int64_t time_us = 0;
  Text32 code{};      // "FAULT_SERVO_OVERHEAT" ...
  Text32 severity{};  // "SEVERITY_ERROR" ...
  bool active = true;
  std::int16_t joint = -1;
  std::uint32_t pick_number = 0;  // the pick running when it was raised, 0 for none
  Text96 text{};
};

}  // namespace handpick::harvest_log
