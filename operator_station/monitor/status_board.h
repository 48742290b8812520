// The newest RobotStatus of every robot seen, rendered one line per robot for
// `handpick-monitor status`. Pure (the caller passes the time); allocates, not for hot paths.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "handpick_robot.h"

namespace handpick::monitor {

// The arm joints' feedback from the robot's newest JointState (waist, shoulder, elbow, wrist
// pitch), shown beside its status.
using JointServos = std::array<handpick_ServoState, handpick_JOINT_COUNT>;

// Column titles matching StatusLine().
std::string StatusHeader();

// One robot's status columns, without the servo and age columns.
std::string StatusFields(const handpick_RobotStatus& status);

// The TEMP_C and LOAD_% columns: each joint's temperature (whole degrees) and load (percent of
// the servo's maximum torque, signed), waist first, "/" between; "?" for a stale reading, "-"
// before the first JointState.
std::string ServoFields(const std::optional<JointServos>& joints);

// StatusFields(), ServoFields() and the age of the status (`age_us`, shown in seconds; a
// negative age as 0).
std::string StatusLine(const handpick_RobotStatus& status, const std::optional<JointServos>& joints,
                       std::int64_t age_us);

// One robot as JSON: the status's fields (shared/wire/sample_json.h), "age_s", and "joints":
// [{"name": "waist", "temperature_c", "load_fraction", "stale"}, ...] (null before the first
// JointState).
nlohmann::json StatusJson(const handpick_RobotStatus& status,
                          const std::optional<JointServos>& joints, std::int64_t age_us);

class RobotStatusBoard {
 public:
  // Keeps `status`, taken at `received_us` on this machine's monotonic clock, as its robot's
  // newest; true when that robot's StatusFields() changed (a new robot counts as a change; seq
  // and time_us alone do not). Ages count from `received_us`: the robot's wall clock may be
  // hours off this machine's.
  bool Update(const handpick_RobotStatus& status, std::int64_t received_us);
  // Keeps the arm joints' feedback of `joint_state` for its robot; true when that robot has a
  // status and a temperature shown changed (loads change every cycle: they are shown, not
  // announced).
  bool UpdateJoints(const handpick_JointState& joint_state);

  bool empty() const { return robots_.empty(); }
  std::size_t size() const { return robots_.size(); }
  bool Has(std::string_view robot_id) const;
  // True when every robot shown has sent its joints' feedback too.
  bool AllHaveJoints() const;
  // Robot ids in sorted order.
  std::vector<std::string> RobotIds() const;
  // StatusLine() of `robot_id`; "" when unknown.
  std::string LineOf(std::string_view robot_id, std::int64_t now_us) const;
  // StatusHeader() and one line per robot (sorted by id), each ending in a newline.
  std::string Render(std::int64_t now_us) const;
  // StatusJson() of `robot_id` as one compact line (no newline); "" when unknown.
  std::string JsonOf(std::string_view robot_id, std::int64_t now_us) const;
  // JsonOf() every robot (sorted by id), each ending in a newline.
  std::string RenderJson(std::int64_t now_us) const;

 private:
  struct Entry {
    handpick_RobotStatus status;
    std::int64_t received_us = 0;
  };
  std::optional<JointServos> JointsOf(std::string_view robot_id) const;

  std::map<std::string, Entry, std::less<>> robots_;
  // By robot, whether or not its status has arrived yet (joint states come at 50 Hz).
  std::map<std::string, JointServos, std::less<>> joints_;
};

}  // namespace handpick::monitor
