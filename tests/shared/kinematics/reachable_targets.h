// Random reachable targets for tests and the benchmark: forward kinematics of random joint
// vectors inside the configured limits whose wrist clears the interference limits.
#pragma once

#include <cstdint>
#include <vector>

#include "shared/kinematics/arm_model.h"
#include "shared/kinematics/ik_result.h"

namespace handpick::kinematics::testing {

// A joint vector known to be admissible and the target it reaches.
struct ReachableSample {
  JointVector joints_rad;
  IkTarget target;
};

// `count` samples drawn uniformly in joint space (deterministic for a given `seed`).
std::vector<ReachableSample> SampleReachableTargets(const ArmModel& model, int count,
                                                    std::uint32_t seed);

// The seed's arm: the built-in default robot config's arm section.
ArmModel DefaultArm();

}  // namespace handpick::kinematics::testing
