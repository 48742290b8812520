#include "shared/kinematics/joint_vector.h"

#include <cmath>

namespace handpick::kinematics {

const char* JointName(int joint) {
  switch (joint) {
    case kWaist:
      return "waist";
    case kShoulder:
      return "shoulder";
    case kElbow:
      return "elbow";
    case kWristPitch:
      return "wrist_pitch";
    default:
      return "unknown joint";
  }
}

double WrapNearest(double angle_rad, double reference_rad, double min_rad, double max_rad) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  // Fast path, the usual case: already inside the limits and within half a turn.
  if (std::abs(angle_rad - reference_rad) <= std::numbers::pi &&
      WithinLimits(angle_rad, min_rad, max_rad)) {
    return angle_rad;
  }
  const double nearest = angle_rad + kTurn * std::round((reference_rad - angle_rad) / kTurn);
  const auto inside = [&](double a) { return WithinLimits(a, min_rad, max_rad); };
  if (inside(nearest)) return nearest;
  // The next representatives on either side; the one nearer the reference wins if both fit.
  const double below = nearest - kTurn;
  const double above = nearest + kTurn;
  const bool below_fits = inside(below);
  const bool above_fits = inside(above);
  if (below_fits && above_fits) {
    return std::abs(below - reference_rad) <= std::abs(above - reference_rad) ? below : above;
  }
  if (below_fits) return below;
  if (above_fits) return above;
  return nearest;
}

}  // namespace handpick::kinematics
