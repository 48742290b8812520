#include "shared/hand/gesture_detector.h"

#include <cmath>

#include "shared/hand/config_issue.h"

namespace handpick::hand {
namespace {

std::int64_t MsToUs(double ms) { return static_cast<std::int64_t>(std::llround(ms * 1e3)); }

// The index fingertip's offset from the palm along the palm normal, mm (grows as the finger
// bends toward the side the palm faces); empty when the frame's geometry is unusable.
std::optional<double> FingertipLevelMm(const HandState& hand) {
  const Eigen::Vector3d& tip = hand.finger(Finger::kIndex).tip_position_mm;
  const double normal_length = hand.palm_normal.norm();
  if (!tip.allFinite() || !hand.palm_position_mm.allFinite() || !std::isfinite(normal_length) ||
      normal_length < 0.5) {
    return std::nullopt;
  }
  return (tip - hand.palm_position_mm).dot(hand.palm_normal / normal_length);
}

}  // namespace

const char* ToString(GestureType type) {
  switch (type) {
    case GestureType::kTap:
      return "tap";
    case GestureType::kDoubleTap:
      return "double tap";
    case GestureType::kPinch:
      return "pinch";
    case GestureType::kHarvestTrigger:
      return "harvest trigger";
  }
  return "unknown";
}

GestureParams ToParams(const config::GestureConfig& config) {
  GestureParams params;
  params.harvest = config.harvest_gesture() == config::PINCH ? HarvestGestureKind::kPinch
                                                             : HarvestGestureKind::kDoubleTap;
  params.press_depth_mm = config.press_depth_mm();
  params.release_depth_mm = config.release_depth_mm();
  params.min_tap_duration_ms = config.min_tap_duration_ms();
  params.max_tap_duration_ms = config.max_tap_duration_ms();
  params.max_double_tap_interval_ms = config.max_double_tap_interval_ms();
  params.refractory_ms = config.refractory_ms();
  params.rest_time_constant_ms = config.rest_time_constant_ms();
  params.pinch_on_strength = config.pinch_on_strength();
  params.pinch_off_strength = config.pinch_off_strength();
  return params;
}

std::vector<config::ConfigIssue> ValidateGestureConfig(const config::GestureConfig& config,
                                                       const std::string& field_prefix) {
  std::vector<config::ConfigIssue> issues;
  if (config.harvest_gesture() == config::HARVEST_GESTURE_UNSPECIFIED) {
    issues.push_back(FieldIssue(field_prefix + ".harvest_gesture",
                                "harvest gesture must be DOUBLE_TAP or PINCH"));
  }
  if (!(config.release_depth_mm() < config.press_depth_mm())) {
    issues.push_back(FieldIssue(field_prefix + ".release_depth_mm",
                                "release depth must be below press_depth_mm, or a tap never ends"));
  }
  if (!(config.pinch_off_strength() < config.pinch_on_strength())) {
    issues.push_back(FieldIssue(field_prefix + ".pinch_off_strength",
                                "pinch_off_strength must be below pinch_on_strength (hysteresis)"));
  }
  return issues;
}

bool GestureDetector::Update(std::int64_t timestamp_us, const HandState& hand,
                             GestureEvents* events) {
  const std::optional<double> level_mm = FingertipLevelMm(hand);
  if (!level_mm || (last_timestamp_us_ && timestamp_us <= *last_timestamp_us_)) return false;
  const double dt_s =
      last_timestamp_us_ ? static_cast<double>(timestamp_us - *last_timestamp_us_) * 1e-6 : 0.0;
  last_timestamp_us_ = timestamp_us;
  TrackTap(timestamp_us, dt_s, *level_mm, events);
  if (std::isfinite(hand.pinch_strength)) TrackPinch(timestamp_us, hand.pinch_strength, events);
  return true;
}

void GestureDetector::HandLost() {
  tap_state_ = TapState::kIdle;
  pending_tap_us_.reset();
  rest_level_mm_.reset();
  pinching_.reset();
}

std::optional<double> GestureDetector::tap_depth_mm() const {
  if (!rest_level_mm_) return std::nullopt;
  return level_mm_ - *rest_level_mm_;
}

void GestureDetector::TrackTap(std::int64_t timestamp_us, double dt_s, double level_mm,
                               GestureEvents* events) {
  level_mm_ = level_mm;
  if (!rest_level_mm_) {
    rest_level_mm_ = level_mm;
    return;
  }
  const double depth_mm = level_mm - *rest_level_mm_;
  const std::int64_t pressed_us = timestamp_us - press_start_us_;
  switch (tap_state_) {
    case TapState::kIdle:
      if (depth_mm >= params_.press_depth_mm) {
        tap_state_ = TapState::kPressed;
        press_start_us_ = timestamp_us;
      } else if (depth_mm <= params_.release_depth_mm) {
        FollowRest(dt_s, depth_mm);  // not while a dip is on its way down
      }
      break;
    case TapState::kPressed:
      if (depth_mm <= params_.release_depth_mm) {
        tap_state_ = TapState::kIdle;
        if (pressed_us >= MsToUs(params_.min_tap_duration_ms)) CompleteTap(timestamp_us, events);
      } else if (pressed_us > MsToUs(params_.max_tap_duration_ms)) {
        tap_state_ = TapState::kAwaitRelease;  // a slow curl, not a tap
      }
      break;
    case TapState::kAwaitRelease:
      // A dip held too long is a new resting pose: adopt it, so the detector re-arms.
      FollowRest(dt_s, depth_mm);
      if (depth_mm <= params_.release_depth_mm) tap_state_ = TapState::kIdle;
      break;
  }
}

void GestureDetector::FollowRest(double dt_s, double depth_mm) {
  const double follow = 1 - std::exp(-dt_s * 1e3 / params_.rest_time_constant_ms);
  *rest_level_mm_ += follow * depth_mm;
}

void GestureDetector::CompleteTap(std::int64_t timestamp_us, GestureEvents* events) {
  if (InRefractory(timestamp_us)) return;
  events->Push(GestureType::kTap, timestamp_us);
  const bool doubles = pending_tap_us_ && timestamp_us - *pending_tap_us_ <=
                                              MsToUs(params_.max_double_tap_interval_ms);
  if (!doubles) {
    pending_tap_us_ = timestamp_us;
    return;
  }
  pending_tap_us_.reset();
  events->Push(GestureType::kDoubleTap, timestamp_us);
  refractory_until_us_ = timestamp_us + MsToUs(params_.refractory_ms);
  if (params_.harvest == HarvestGestureKind::kDoubleTap) TriggerHarvest(timestamp_us, events);
}

void GestureDetector::TrackPinch(std::int64_t timestamp_us, double strength,
                                 GestureEvents* events) {
  if (!pinching_) {
    // A hand that arrives already pinched must open first: entering is not a pinch.
    pinching_ = strength >= params_.pinch_off_strength;
    return;
  }
  if (*pinching_) {
    if (strength < params_.pinch_off_strength) pinching_ = false;
    return;
  }
  if (strength < params_.pinch_on_strength) return;
  pinching_ = true;
  if (InRefractory(timestamp_us)) return;
  events->Push(GestureType::kPinch, timestamp_us);
  if (params_.harvest == HarvestGestureKind::kPinch) {
    refractory_until_us_ = timestamp_us + MsToUs(params_.refractory_ms);
    TriggerHarvest(timestamp_us, events);
  }
}

void GestureDetector::TriggerHarvest(std::int64_t timestamp_us, GestureEvents* events) {
  events->Push(GestureType::kHarvestTrigger, timestamp_us);
}

bool GestureDetector::InRefractory(std::int64_t timestamp_us) const {
  return refractory_until_us_ && timestamp_us < *refractory_until_us_;
}

}  // namespace handpick::hand
