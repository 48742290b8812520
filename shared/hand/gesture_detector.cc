#include "shared/hand/gesture_detector.h"

#include <algorithm>
#include <cmath>

#include "shared/hand/config_issue.h"

namespace handpick::hand {
namespace {

std::int64_t MsToUs(double ms) { return static_cast<std::int64_t>(std::llround(ms * 1e3)); }

}  // namespace

std::optional<double> FingertipLevelMm(const HandState& hand) {
  const Eigen::Vector3d& tip = hand.finger(Finger::kIndex).tip_position_mm;
  const double normal_length = hand.palm_normal.norm();
  if (!tip.allFinite() || !hand.palm_position_mm.allFinite() || !std::isfinite(normal_length) ||
      normal_length < 0.5) {
    return std::nullopt;
  }
  return (tip - hand.palm_position_mm).dot(hand.palm_normal / normal_length);
}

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
  params.tap_return_fraction = config.tap_return_fraction();
  params.partner_return_fraction = config.partner_return_fraction();
  params.min_tap_duration_ms = config.min_tap_duration_ms();
  params.max_tap_duration_ms = config.max_tap_duration_ms();
  params.min_tap_width_ms = config.min_tap_width_ms();
  params.max_tap_width_ms = config.max_tap_width_ms();
  params.max_tap_speed_mm_s = config.max_tap_speed_mm_s();
  params.min_double_tap_interval_ms = config.min_double_tap_interval_ms();
  params.max_double_tap_interval_ms = config.max_double_tap_interval_ms();
  params.refractory_ms = config.refractory_ms();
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
  if (!(config.min_tap_duration_ms() < config.max_tap_duration_ms())) {
    issues.push_back(FieldIssue(field_prefix + ".min_tap_duration_ms",
                                "min_tap_duration_ms must be below max_tap_duration_ms"));
  }
  if (config.partner_return_fraction() > config.tap_return_fraction()) {
    issues.push_back(FieldIssue(field_prefix + ".partner_return_fraction",
                                "partner_return_fraction (a double tap's weaker tap) must not be "
                                "above tap_return_fraction (a full tap)"));
  }
  if (!(config.min_tap_width_ms() < config.max_tap_width_ms())) {
    issues.push_back(FieldIssue(field_prefix + ".min_tap_width_ms",
                                "min_tap_width_ms must be below max_tap_width_ms"));
  }
  if (!(config.max_tap_width_ms() < config.max_tap_duration_ms())) {
    issues.push_back(FieldIssue(field_prefix + ".max_tap_width_ms",
                                "max_tap_width_ms (at half depth) must be below "
                                "max_tap_duration_ms (the whole tap), or the width never binds"));
  }
  if (!(config.min_double_tap_interval_ms() < config.max_double_tap_interval_ms())) {
    issues.push_back(
        FieldIssue(field_prefix + ".min_double_tap_interval_ms",
                   "min_double_tap_interval_ms must be below max_double_tap_interval_ms"));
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
  last_timestamp_us_ = timestamp_us;
  history_.Push({timestamp_us, *level_mm});
  const TapFound tap = TapEndsNow();
  if (tap.level != TapLevel::kNone) CompleteTap(timestamp_us, tap, events);
  if (std::isfinite(hand.pinch_strength)) TrackPinch(timestamp_us, hand.pinch_strength, events);
  return true;
}

void GestureDetector::HandLost() {
  history_.Clear();
  last_tap_us_.reset();
  pending_tap_us_.reset();
  partner_us_.reset();
  pinching_.reset();
}

std::optional<double> GestureDetector::dip_depth_mm() const {
  if (history_.empty()) return std::nullopt;
  double deepest_mm = 0;
  for (std::size_t start = FirstTapStart(); start + 2 < history_.size(); ++start) {
    deepest_mm = std::max(deepest_mm, DeepestDip(start).depth_mm);
  }
  return deepest_mm;
}

std::size_t GestureDetector::FirstTapStart() const {
  const std::int64_t now_us = history_.newest().timestamp_us;
  std::int64_t earliest_us = now_us - MsToUs(params_.max_tap_duration_ms);
  if (last_tap_us_) earliest_us = std::max(earliest_us, *last_tap_us_);
  std::size_t first = 0;
  while (first < history_.size() && history_[first].timestamp_us < earliest_us) ++first;
  return first;
}

double GestureDetector::BelowLineMm(std::size_t start, std::size_t i) const {
  const LevelSample& a = history_[start];
  const LevelSample& b = history_.newest();
  const double along = static_cast<double>(history_[i].timestamp_us - a.timestamp_us) /
                       static_cast<double>(b.timestamp_us - a.timestamp_us);
  return history_[i].level_mm - (a.level_mm + along * (b.level_mm - a.level_mm));
}

GestureDetector::Dip GestureDetector::DeepestDip(std::size_t start) const {
  Dip dip;
  for (std::size_t i = start + 1; i + 1 < history_.size(); ++i) {
    const double depth_mm = BelowLineMm(start, i);
    if (depth_mm > dip.depth_mm) dip = {depth_mm, i};
  }
  return dip;
}

double GestureDetector::HalfDepthWidthMs(std::size_t start, const Dip& dip) const {
  // The line meets both ends (0 below it), so each walk stops inside the history.
  const double half_mm = dip.depth_mm / 2;
  const auto crossing_us = [&](std::size_t inside, std::size_t outside) {
    const double a = BelowLineMm(start, inside), b = BelowLineMm(start, outside);
    const double t_in = static_cast<double>(history_[inside].timestamp_us);
    const double t_out = static_cast<double>(history_[outside].timestamp_us);
    return t_in + (t_out - t_in) * (a - half_mm) / (a - b);
  };
  std::size_t left = dip.peak, right = dip.peak;
  while (BelowLineMm(start, left - 1) >= half_mm) --left;
  while (BelowLineMm(start, right + 1) >= half_mm) ++right;
  return (crossing_us(right, right + 1) - crossing_us(left, left - 1)) * 1e-3;
}

bool GestureDetector::IsTap(std::size_t start, const Dip& dip, double max_step_speed_mm_s,
                            double return_fraction) const {
  if (dip.depth_mm < params_.press_depth_mm || max_step_speed_mm_s > params_.max_tap_speed_mm_s) {
    return false;
  }
  // A tap comes back up within its width of its deepest point; a dip that lingers and then
  // drops away is the finger moving on.
  if (history_.newest().timestamp_us - history_[dip.peak].timestamp_us >
      MsToUs(params_.max_tap_width_ms)) {
    return false;
  }
  const double peak_mm = history_[dip.peak].level_mm;
  const double least_mm = return_fraction * dip.depth_mm;
  if (peak_mm - history_[start].level_mm < least_mm ||
      peak_mm - history_.newest().level_mm < least_mm) {
    return false;  // a knee in the level (a curl that stops), not down and back up
  }
  const double width_ms = HalfDepthWidthMs(start, dip);
  return width_ms >= params_.min_tap_width_ms && width_ms <= params_.max_tap_width_ms;
}

double GestureDetector::StepSpeedMmS(std::size_t i) const {
  const LevelSample& a = history_[i];
  const LevelSample& b = history_[i + 1];
  return std::abs(b.level_mm - a.level_mm) * 1e6 /
         static_cast<double>(b.timestamp_us - a.timestamp_us);
}

GestureDetector::TapFound GestureDetector::TapEndsNow() const {
  TapFound found;
  if (history_.size() < 3) return found;
  const std::int64_t now_us = history_.newest().timestamp_us;
  const std::int64_t min_span_us = MsToUs(params_.min_tap_duration_ms);
  const std::size_t first = FirstTapStart();
  // Latest start first, so the fastest step from each start to now accumulates as we go.
  double max_step_speed_mm_s = StepSpeedMmS(history_.size() - 2);
  for (std::size_t start = history_.size() - 2; start-- > first;) {
    max_step_speed_mm_s = std::max(max_step_speed_mm_s, StepSpeedMmS(start));
    if (now_us - history_[start].timestamp_us < min_span_us) continue;
    const Dip dip = DeepestDip(start);
    if (IsTap(start, dip, max_step_speed_mm_s, params_.tap_return_fraction)) {
      return {TapLevel::kFull, history_[start].timestamp_us};
    }
    if (found.level == TapLevel::kNone &&
        IsTap(start, dip, max_step_speed_mm_s, params_.partner_return_fraction)) {
      found = {TapLevel::kPartner, history_[start].timestamp_us};
    }
  }
  return found;
}

bool GestureDetector::PairsWith(std::optional<std::int64_t> other_us,
                                std::int64_t timestamp_us) const {
  if (!other_us) return false;
  const std::int64_t interval_us = timestamp_us - *other_us;
  return interval_us >= MsToUs(params_.min_double_tap_interval_ms) &&
         interval_us <= MsToUs(params_.max_double_tap_interval_ms);
}

void GestureDetector::CompleteTap(std::int64_t timestamp_us, const TapFound& tap,
                                  GestureEvents* events) {
  if (tap.level == TapLevel::kPartner) {
    // Alone it is no tap: it pairs with the full tap before it, or waits for one after it.
    if (!InRefractory(timestamp_us) && PairsWith(pending_tap_us_, timestamp_us)) {
      last_tap_us_ = timestamp_us;
      events->Push(GestureType::kTap, timestamp_us);
      EmitDoubleTap(timestamp_us, events);
    } else if (!partner_us_ || tap.start_us > *partner_us_) {
      partner_us_ = timestamp_us;  // a new dip (not the one already seen)
    }
    return;
  }
  last_tap_us_ = timestamp_us;
  // A partner seen before this tap's own dip began pairs with it; it is used up either way.
  const std::optional<std::int64_t> partner_us =
      partner_us_ && *partner_us_ < tap.start_us ? partner_us_ : std::nullopt;
  partner_us_.reset();
  if (InRefractory(timestamp_us)) return;
  events->Push(GestureType::kTap, timestamp_us);
  if (PairsWith(pending_tap_us_, timestamp_us) || PairsWith(partner_us, timestamp_us)) {
    EmitDoubleTap(timestamp_us, events);
  } else {
    pending_tap_us_ = timestamp_us;
  }
}

void GestureDetector::EmitDoubleTap(std::int64_t timestamp_us, GestureEvents* events) {
  pending_tap_us_.reset();
  partner_us_.reset();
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
