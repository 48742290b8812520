// The seed's mapping (§2.8.1, Eq. 28) from the Leap interaction box to the arm's sector-ring
// cylinder: Leap x → waist angle θ (left edge → waist_left, right edge → waist_right),
// Leap z → radius r (far edge z = -depth/2 → max radius, near edge → min radius),
// Leap y → height z_a (bottom → min height, top → max height); the target is
// (r cos θ, r sin θ, z_a) in the robot base frame. Points outside are clamped to the edge.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "shared/config/config_loader.h"

namespace handpick::hand {

// Which input axes were outside their range and clamped to its edge.
struct ClampedAxes {
  bool x = false;
  bool y = false;
  bool z = false;
  bool any() const { return x || y || z; }
};

// A robot-frame target (metres) and the Leap axes that were clamped to reach it.
struct MappedTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  ClampedAxes clamped;
};

// A Leap point (millimetres) from a robot point; `clamped` names the Leap axes whose
// workspace coordinate (θ → x, height → y, radius → z) was outside and clamped.
struct BoxPoint {
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  ClampedAxes clamped;
};

// Issues of `config` beyond the schema's bounds (box sizes positive, radii and heights
// ordered, angles distinct); `field_prefix` is its path, e.g. "hand.mapping".
std::vector<config::ConfigIssue> ValidateMappingConfig(const config::MappingConfig& config,
                                                       const std::string& field_prefix);

class WorkspaceMapping {
 public:
  // Throws config::ConfigError when `config` fails ValidateMappingConfig (start-up only).
  explicit WorkspaceMapping(const config::MappingConfig& config);

  // The target for Leap point `palm_mm`; empty when it is not finite.
  std::optional<MappedTarget> Map(const Eigen::Vector3d& palm_mm) const;

  // The Leap point that maps to `target_m` (inverse of Map inside the workspace); empty when
  // it is not finite or lies on the cylinder's axis (no waist angle).
  std::optional<BoxPoint> Unmap(const Eigen::Vector3d& target_m) const;

 private:
  Eigen::Vector3d box_min_mm_;   // left, bottom, far corner
  Eigen::Vector3d box_size_mm_;  // width, height, depth
  double waist_left_rad_;
  double waist_sweep_rad_;  // waist_right - waist_left, signed
  double far_radius_m_;     // radius at z = box_min (far edge)
  double radius_span_m_;    // near radius - far radius (negative by default)
  double bottom_height_m_;
  double height_span_m_;
};

}  // namespace handpick::hand
