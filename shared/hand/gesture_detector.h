// Index-finger tap, double tap and pinch detection from tracked hand frames. A tap is the
// index fingertip dipping below its resting level, measured along the palm normal relative to
// the palm (so moving or turning the whole hand is not a tap), past press_depth and back above
// release_depth within [min, max] tap duration. A double tap is emitted in the frame its
// second tap completes. Pure: time comes from the frames' timestamps.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "shared/config/config_loader.h"
#include "shared/hand/gesture_event.h"
#include "shared/hand/hand_frame.h"

namespace handpick::hand {

enum class HarvestGestureKind : std::uint8_t { kDoubleTap, kPinch };

struct GestureParams {
  HarvestGestureKind harvest = HarvestGestureKind::kDoubleTap;
  double press_depth_mm = 12;
  double release_depth_mm = 5;
  double min_tap_duration_ms = 0;
  double max_tap_duration_ms = 350;
  double max_double_tap_interval_ms = 500;
  double refractory_ms = 1000;         // after a double tap or harvest trigger
  double rest_time_constant_ms = 400;  // resting level's drift tracking while idle
  double pinch_on_strength = 0.85;
  double pinch_off_strength = 0.5;
};

// Parameters from `hand.gestures`.
GestureParams ToParams(const config::GestureConfig& config);

// Issues of `config` beyond the schema's bounds (release shallower than press, pinch
// hysteresis ordered, harvest gesture specified); `field_prefix` is e.g. "hand.gestures".
std::vector<config::ConfigIssue> ValidateGestureConfig(const config::GestureConfig& config,
                                                       const std::string& field_prefix);

class GestureDetector {
 public:
  explicit GestureDetector(const GestureParams& params) : params_(params) {}

  // Feeds one frame with a tracked hand; appends this frame's events to `events`. Returns
  // false (state untouched) when the timestamp is not after the previous frame's or the
  // hand's positions are not finite.
  bool Update(std::int64_t timestamp_us, const HandState& hand, GestureEvents* events);

  // The hand was lost (or replaced): a tap in progress and a pending first tap are cancelled.
  void HandLost();

  // The fingertip's current depth below its resting level, mm (empty before a hand is seen).
  std::optional<double> tap_depth_mm() const;

 private:
  enum class TapState : std::uint8_t { kIdle, kPressed, kAwaitRelease };

  void TrackTap(std::int64_t timestamp_us, double dt_s, double level_mm, GestureEvents* events);
  void FollowRest(double dt_s, double depth_mm);
  void CompleteTap(std::int64_t timestamp_us, GestureEvents* events);
  void TrackPinch(std::int64_t timestamp_us, double strength, GestureEvents* events);
  void TriggerHarvest(std::int64_t timestamp_us, GestureEvents* events);
  bool InRefractory(std::int64_t timestamp_us) const;

  GestureParams params_;
  std::optional<std::int64_t> last_timestamp_us_;
  std::optional<std::int64_t> refractory_until_us_;
  TapState tap_state_ = TapState::kIdle;
  std::int64_t press_start_us_ = 0;
  std::optional<std::int64_t> pending_tap_us_;  // completion of a first tap awaiting a second
  std::optional<double> rest_level_mm_;
  double level_mm_ = 0;
  std::optional<bool> pinching_;  // empty until the hand's first frame
};

}  // namespace handpick::hand
