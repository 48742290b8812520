#include "robot_server/hardware/sim/servo_model.h"

#include <algorithm>
#include <array>
#include <numbers>

namespace handpick::hardware {
namespace {

constexpr double kRpmToRadS = 2.0 * std::numbers::pi / 60.0;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// MX-28 (either protocol): 4096 ticks a turn, 55 rpm, 2.5 N·m, 1.4 A, 72 g.
constexpr ServoModelSpec Mx28(std::string_view name) {
  return {name, 4095, 2.0 * std::numbers::pi / 4096.0, 55.0 * kRpmToRadS, 2.5, 1.4, 0.072};
}

// AX-12A: 1024 ticks over 300°, 59 rpm, 1.5 N·m, 1.5 A, 54.6 g.
constexpr ServoModelSpec kAx12a{"ax12a", 1023,  300.0 * kDegToRad / 1024.0, 59.0 * kRpmToRadS, 1.5,
                                1.5,     0.0546};

constexpr std::array<ServoModelSpec, 3> kModels = {Mx28("mx28-p1"), Mx28("mx28-p2"), kAx12a};

}  // namespace

std::optional<ServoModelSpec> FindServoModel(std::string_view model) {
  for (const auto& spec : kModels) {
    if (spec.name == model) return spec;
  }
  return std::nullopt;
}

std::string_view KnownServoModels() { return "mx28-p1, mx28-p2, ax12a"; }

JointTravel TravelOf(const ServoModelSpec& spec, const config::JointServoConfig& joint) {
  const double sign = joint.direction() < 0 ? -1.0 : 1.0;
  // The servo's angle limits, when configured, narrow its raw range.
  const int low_tick =
      std::clamp(joint.has_min_position_ticks() ? joint.min_position_ticks() : 0, 0, spec.max_tick);
  const int high_tick =
      std::clamp(joint.has_max_position_ticks() ? joint.max_position_ticks() : spec.max_tick, 0,
                 spec.max_tick);
  const double low = (low_tick - joint.zero_offset_ticks()) * spec.rad_per_tick * sign;
  const double high = (high_tick - joint.zero_offset_ticks()) * spec.rad_per_tick * sign;
  return {std::min(low, high), std::max(low, high)};
}

}  // namespace handpick::hardware
