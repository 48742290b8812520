// Angle → pulse width of a hobby PWM servo, linear over its configured range.
#pragma once

#include <optional>

#include "handpick/config/servo.pb.h"

namespace handpick::hardware {

class PwmServoMapping {
 public:
  explicit PwmServoMapping(const config::PwmServoConfig& config);

  // Pulse width for `deg`, microseconds; nullopt when NaN or outside [min_deg, max_deg].
  std::optional<double> PulseForAngle(double deg) const;
  // Angle a pulse width commands, degrees (inverse of PulseForAngle, unchecked).
  double AngleForPulse(double pulse_us) const;
  double period_us() const { return period_us_; }

 private:
  double min_pulse_us_;
  double us_per_deg_;
  double min_deg_;
  double max_deg_;
  double period_us_;
};

}  // namespace handpick::hardware
