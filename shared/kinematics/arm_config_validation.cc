#include "shared/kinematics/arm_config_validation.h"

#include <fmt/format.h>

#include <cmath>

namespace handpick::kinematics {
namespace {

// The merged configuration has no single file; issues name it this way.
constexpr char kConfigName[] = "<effective robot config>";
// Angles and offsets closer than this to the required value count as equal.
constexpr double kStructureTolerance = 1e-9;

// Collects issues under one field prefix such as "arm".
class IssueList {
 public:
  explicit IssueList(std::string prefix) : prefix_(std::move(prefix)) {}

  void Add(const std::string& field, std::string reason) {
    issues_.push_back({kConfigName, 0, 0, prefix_ + "." + field, std::move(reason)});
  }
  std::vector<config::ConfigIssue> Take() { return std::move(issues_); }

 private:
  std::string prefix_;
  std::vector<config::ConfigIssue> issues_;
};

bool Near(double value, double wanted) { return std::abs(value - wanted) <= kStructureTolerance; }

// Checks one joint's presence, D-H structure and limits.
void CheckJoint(const std::string& name, bool present, const config::RevoluteJointConfig& joint,
                double wanted_alpha_deg, bool offset_allowed, bool needs_length,
                IssueList& issues) {
  if (!present) {
    issues.Add(name, "missing; give the joint's D-H link (d_m, a_m, alpha_deg) and limits");
    return;
  }
  for (const double value : {joint.d_m(), joint.a_m(), joint.alpha_deg(), joint.min_deg(),
                             joint.max_deg(), joint.motion_weight()}) {
    if (!std::isfinite(value)) {
      issues.Add(name, "has a non-finite number (nan or inf); every value must be finite");
      return;
    }
  }
  if (!Near(joint.alpha_deg(), wanted_alpha_deg)) {
    issues.Add(name + ".alpha_deg",
               fmt::format("is {}, but the closed-form IK needs {} (seed Table 1 as standard D-H)",
                           joint.alpha_deg(), wanted_alpha_deg));
  }
  if (!offset_allowed && !Near(joint.d_m(), 0)) {
    issues.Add(name + ".d_m", fmt::format("is {} m, but the links after the waist must lie in one "
                                          "plane through the waist axis: set 0",
                                          joint.d_m()));
  }
  if (needs_length && !(joint.a_m() > 0)) {
    issues.Add(name + ".a_m",
               fmt::format("is {} m; the shoulder and elbow links need a length > 0", joint.a_m()));
  }
  if (!(joint.min_deg() < joint.max_deg())) {
    issues.Add(name + ".max_deg", fmt::format("({}) must be above min_deg ({}): the joint "
                                              "would have no range of motion",
                                              joint.max_deg(), joint.min_deg()));
  }
}

// The smoothness criterion needs at least one joint whose motion counts.
void CheckWeights(const config::ArmConfig& config, IssueList& issues) {
  const double total = config.waist().motion_weight() + config.shoulder().motion_weight() +
                       config.elbow().motion_weight() + config.wrist_pitch().motion_weight();
  if (!(total > 0)) {
    issues.Add("waist.motion_weight",
               "every joint's motion_weight is 0, so the smoothness step could not choose between "
               "solutions: give at least one joint a weight > 0");
  }
}

// The wrist centre can never be farther from the waist axis than the links reach.
void CheckInterference(const config::ArmConfig& config, IssueList& issues) {
  const double reach_m = config.waist().a_m() + config.shoulder().a_m() + config.elbow().a_m();
  const double min_radius_m = config.interference().min_wrist_radius_m();
  if (min_radius_m >= reach_m) {
    issues.Add("interference.min_wrist_radius_m",
               fmt::format("is {} m, but the wrist centre reaches at most {} m from the waist "
                           "axis, so no target would be reachable: lower it",
                           min_radius_m, reach_m));
  }
}

}  // namespace

std::vector<config::ConfigIssue> ValidateArmConfig(const config::ArmConfig& config,
                                                   const std::string& field_prefix) {
  IssueList issues(field_prefix);
  CheckJoint("waist", config.has_waist(), config.waist(), 90, true, false, issues);
  CheckJoint("shoulder", config.has_shoulder(), config.shoulder(), 0, false, true, issues);
  CheckJoint("elbow", config.has_elbow(), config.elbow(), 0, false, true, issues);
  CheckJoint("wrist_pitch", config.has_wrist_pitch(), config.wrist_pitch(), 0, false, false,
             issues);
  CheckWeights(config, issues);
  CheckInterference(config, issues);
  return issues.Take();
}

}  // namespace handpick::kinematics
