// The arm's position at start-up, read so that one bad reply cannot become the first goal:
// a robot restarted mid-motion (or on a noisy line) starts its goals where the servos are.
#pragma once

#include <optional>

#include "robot_server/hardware/joint_bus_interface.h"
#include "shared/kinematics/joint_vector.h"

namespace handpick::robot {

struct StartupReadOptions {
  int max_reads = 50;       // give up after this many reads
  double agree_rad = 0.01;  // two reads in a row agree when every joint is this close
};

// Reads every joint until each has given two fresh readings in a row that agree within
// agree_rad (a corrupted value that slipped past the checksum would have to repeat itself) and
// returns those; a stale reading is no reading, so on a noisy line each joint agrees on its own
// good replies. `feedback` holds the last read. Empty when some joint did not agree within
// max_reads.
std::optional<kinematics::JointVector> ReadAgreedPositions(hardware::JointBusInterface& bus,
                                                           const StartupReadOptions& options,
                                                           hardware::JointFeedbacks* feedback);

}  // namespace handpick::robot
