// Joint states as `handpick-monitor echo joint_state --json` prints them, turned back into
// the wire struct so the system tests' motion checks (tests/system/motion_checks.h) apply.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "handpick_robot.h"

namespace handpick::network_testing {

// The samples stamped in [from_us, to_us), in arrival order; malformed lines are skipped.
std::vector<handpick_JointState> JointStatesFromJson(const std::vector<nlohmann::json>& samples,
                                                     std::int64_t from_us,
                                                     std::int64_t to_us = INT64_MAX);

}  // namespace handpick::network_testing
