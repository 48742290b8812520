// The newest RobotStatus of every robot seen, rendered one line per robot for
// `handpick-monitor status`. Pure (the caller passes the time); allocates, not for hot paths.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "handpick_robot.h"

namespace handpick::monitor {

// Column titles matching StatusLine().
std::string StatusHeader();

// One robot's line without the age column; equal lines mean nothing shown has changed.
std::string StatusFields(const handpick_RobotStatus& status);

// StatusFields() plus the age of the status (`age_us`, shown in seconds; a negative age as 0).
std::string StatusLine(const handpick_RobotStatus& status, std::int64_t age_us);

class RobotStatusBoard {
 public:
  // Keeps `status`, taken at `received_us` on this machine's monotonic clock, as its robot's
  // newest; true when that robot's StatusFields() changed (a new robot counts as a change; seq
  // and time_us alone do not). Ages count from `received_us`: the robot's wall clock may be
  // hours off this machine's.
  bool Update(const handpick_RobotStatus& status, std::int64_t received_us);

  bool empty() const { return robots_.empty(); }
  std::size_t size() const { return robots_.size(); }
  bool Has(std::string_view robot_id) const;
  // Robot ids in sorted order.
  std::vector<std::string> RobotIds() const;
  // StatusLine() of `robot_id`; "" when unknown.
  std::string LineOf(std::string_view robot_id, std::int64_t now_us) const;
  // StatusHeader() and one line per robot (sorted by id), each ending in a newline.
  std::string Render(std::int64_t now_us) const;

 private:
  struct Entry {
    handpick_RobotStatus status;
    std::int64_t received_us = 0;
  };
  std::map<std::string, Entry, std::less<>> robots_;
};

}  // namespace handpick::monitor
