#include "robot_server/hardware/tool_drivers/pwm_servo_mapping.h"

#include <cmath>

namespace handpick::hardware {

PwmServoMapping::PwmServoMapping(const config::PwmServoConfig& config)
    : min_pulse_us_(config.min_pulse_us()),
      us_per_deg_((config.max_pulse_us() - config.min_pulse_us()) / config.range_deg()),
      min_deg_(config.min_deg()),
      max_deg_(config.max_deg()),
      period_us_(config.period_us()) {}

std::optional<double> PwmServoMapping::PulseForAngle(double deg) const {
  if (!std::isfinite(deg) || deg < min_deg_ || deg > max_deg_) return std::nullopt;
  return min_pulse_us_ + deg * us_per_deg_;
}

double PwmServoMapping::AngleForPulse(double pulse_us) const {
  return (pulse_us - min_pulse_us_) / us_per_deg_;
}

}  // namespace handpick::hardware
