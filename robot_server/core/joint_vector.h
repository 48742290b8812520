// Joint-space values of the positioning arm (waist, shoulder, elbow, wrist pitch), radians.
#pragma once

#include <Eigen/Core>

namespace handpick::robot {

using JointVector = Eigen::Matrix<double, 4, 1>;

}  // namespace handpick::robot
