// The robot's active self-check in the station's status line.
#pragma once

#include <string>

#include "handpick_robot.h"

namespace handpick::station {

// Each joint's self-check result, e.g. "check waist ok, shoulder FAILED, elbow ok, wrist_pitch
// running"; empty while no joint has a result. Only item names the robot uses for its joints
// are shown, spelled from this table, never copied from the sample: a faulty or hostile robot
// cannot put text on the terminal.
std::string SelfCheckLine(const handpick_RobotStatus& status);

}  // namespace handpick::station
