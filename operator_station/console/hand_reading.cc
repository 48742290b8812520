#include "operator_station/console/hand_reading.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace handpick::console {
namespace {

Eigen::Vector3d ToVector(const handpick_Vec3& v) { return {v.x, v.y, v.z}; }

// The thumb's offset from the hand's axis must exceed this to call the side, millimetres.
constexpr double kSideDecisionMm = 10.0;

}  // namespace

int CountExtendedFingers(const handpick_HandFrameSample& sample) {
  if (!sample.hand_present) return 0;
  const Eigen::Vector3d palm = ToVector(sample.palm_position_mm);
  int extended = 0;
  for (std::size_t f = 0; f < handpick_FINGER_COUNT; ++f) {
    const double threshold_mm = f == 0 ? kThumbExtendedMm : kFingerExtendedMm;
    if ((ToVector(sample.fingertips_mm[f]) - palm).norm() > threshold_mm) ++extended;
  }
  return extended;
}

std::string_view EstimateHandSide(const handpick_HandFrameSample& sample) {
  if (!sample.hand_present) return "unknown";
  const Eigen::Vector3d palm = ToVector(sample.palm_position_mm);
  const Eigen::Vector3d direction = ToVector(sample.fingertips_mm[2]) - palm;
  const Eigen::Vector3d across = ToVector(sample.palm_normal).cross(direction);
  if (!across.allFinite() || across.norm() < 1e-9) return "unknown";
  const double thumb_offset_mm =
      (ToVector(sample.fingertips_mm[0]) - palm).dot(across.normalized());
  if (!std::isfinite(thumb_offset_mm) || std::abs(thumb_offset_mm) < kSideDecisionMm) {
    return "unknown";
  }
  return thumb_offset_mm > 0 ? "left" : "right";
}

}  // namespace handpick::console
