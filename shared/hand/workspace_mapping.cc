#include "shared/hand/workspace_mapping.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "shared/hand/config_issue.h"

namespace handpick::hand {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Clamps a normalised coordinate to [0, 1], flagging when it had to.
double ClampUnit(double u, bool* clamped) {
  *clamped = u < 0 || u > 1;
  return std::clamp(u, 0.0, 1.0);
}

// `angle_rad` minus `from_rad`, wrapped into the turn centred on half of `sweep_rad`, so
// that angles inside the sector give a fraction in [0, 1] whichever way it turns.
double SweepFraction(double angle_rad, double from_rad, double sweep_rad) {
  const double half = sweep_rad / 2;
  const double offset = std::remainder(angle_rad - from_rad - half, 2 * std::numbers::pi);
  return (half + offset) / sweep_rad;
}

}  // namespace

std::vector<config::ConfigIssue> ValidateMappingConfig(const config::MappingConfig& config,
                                                       const std::string& field_prefix) {
  std::vector<config::ConfigIssue> issues;
  const auto& box = config.box();
  const std::string box_path = field_prefix + ".box.";
  for (const auto& [name, value] :
       {std::pair{"width_mm", box.width_mm()}, std::pair{"height_mm", box.height_mm()},
        std::pair{"depth_mm", box.depth_mm()}}) {
    if (!(value > 0) || !std::isfinite(value)) {
      issues.push_back(FieldIssue(box_path + name, "box size must be a positive number of mm"));
    }
  }
  const auto& ws = config.workspace();
  const std::string ws_path = field_prefix + ".workspace.";
  if (!(ws.min_radius_m() > 0 && ws.min_radius_m() < ws.max_radius_m())) {
    issues.push_back(FieldIssue(ws_path + "min_radius_m",
                                "radii must satisfy 0 < min_radius_m < max_radius_m; fix one"));
  }
  if (!(ws.min_height_m() < ws.max_height_m())) {
    issues.push_back(
        FieldIssue(ws_path + "min_height_m", "min_height_m must be below max_height_m; fix one"));
  }
  if (!(std::abs(ws.waist_left_deg() - ws.waist_right_deg()) > 1e-9)) {
    issues.push_back(
        FieldIssue(ws_path + "waist_right_deg",
                   "waist_left_deg and waist_right_deg must differ (the sector's edges)"));
  }
  return issues;
}

WorkspaceMapping::WorkspaceMapping(const config::MappingConfig& config) {
  auto issues = ValidateMappingConfig(config, "hand.mapping");
  if (!issues.empty()) throw config::ConfigError(std::move(issues));
  const auto& box = config.box();
  const auto& ws = config.workspace();
  box_size_mm_ = Eigen::Vector3d(box.width_mm(), box.height_mm(), box.depth_mm());
  box_min_mm_ =
      Eigen::Vector3d(box.center_x_mm(), box.center_y_mm(), box.center_z_mm()) - box_size_mm_ / 2;
  waist_left_rad_ = ws.waist_left_deg() * kRadPerDeg;
  waist_sweep_rad_ = (ws.waist_right_deg() - ws.waist_left_deg()) * kRadPerDeg;
  far_radius_m_ = ws.max_radius_m();
  radius_span_m_ = ws.min_radius_m() - ws.max_radius_m();
  bottom_height_m_ = ws.min_height_m();
  height_span_m_ = ws.max_height_m() - ws.min_height_m();
}

std::optional<MappedTarget> WorkspaceMapping::Map(const Eigen::Vector3d& palm_mm) const {
  if (!palm_mm.allFinite()) return std::nullopt;
  const Eigen::Vector3d unit = (palm_mm - box_min_mm_).cwiseQuotient(box_size_mm_);
  MappedTarget target;
  const double theta = waist_left_rad_ + ClampUnit(unit.x(), &target.clamped.x) * waist_sweep_rad_;
  const double height = bottom_height_m_ + ClampUnit(unit.y(), &target.clamped.y) * height_span_m_;
  const double radius = far_radius_m_ + ClampUnit(unit.z(), &target.clamped.z) * radius_span_m_;
  target.position_m = Eigen::Vector3d(radius * std::cos(theta), radius * std::sin(theta), height);
  return target;
}

std::optional<BoxPoint> WorkspaceMapping::Unmap(const Eigen::Vector3d& target_m) const {
  if (!target_m.allFinite()) return std::nullopt;
  const double radius = std::hypot(target_m.x(), target_m.y());
  if (radius <= 0) return std::nullopt;
  const double theta = std::atan2(target_m.y(), target_m.x());
  BoxPoint point;
  Eigen::Vector3d unit;
  unit.x() = ClampUnit(SweepFraction(theta, waist_left_rad_, waist_sweep_rad_), &point.clamped.x);
  unit.y() = ClampUnit((target_m.z() - bottom_height_m_) / height_span_m_, &point.clamped.y);
  unit.z() = ClampUnit((radius - far_radius_m_) / radius_span_m_, &point.clamped.z);
  point.position_mm = box_min_mm_ + unit.cwiseProduct(box_size_mm_);
  return point;
}

}  // namespace handpick::hand
