// Index-finger tap, double tap and pinch detection from tracked hand frames. The fingertip's
// level is measured along the palm normal relative to the palm (so moving or turning the whole
// hand is not a tap). A real fingertip drifts and curls by 10-25 mm within half a second, so a
// held resting level hides taps or fakes them; instead a tap is a dip below the straight line
// from the level at the dip's start to the level now (the line follows the drift): deep enough,
// down and back up by a fair share of its depth, of a tap's width, without tracking jumps, all
// within the tap duration. A tap completes in the first frame where the recent levels show one;
// a double tap is emitted in the frame its second tap completes. A double tap needs one full
// tap; its partner (the tap before or after it, within the double-tap interval) may come back
// up by less (hysteresis): a real fingertip moving on its own while it taps (drumming, a curl)
// flattens one side of one of the two dips, and such a dip alone is never an event. Pure: time
// comes from the frames' timestamps; the level history is a fixed ring, so Update() does not
// allocate.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "shared/config/config_loader.h"
#include "shared/hand/gesture_event.h"
#include "shared/hand/hand_frame.h"
#include "shared/hand/ring_buffer.h"

namespace handpick::hand {

enum class HarvestGestureKind : std::uint8_t { kDoubleTap, kPinch };

struct GestureParams {
  HarvestGestureKind harvest = HarvestGestureKind::kDoubleTap;
  double press_depth_mm = 9;             // below the line from the dip's start to now
  double tap_return_fraction = 0.2;      // of the depth, both down and back up
  double partner_return_fraction = 0.1;  // the other tap of a double tap, next to a full one
  double min_tap_duration_ms = 0;     // the line's span
  double max_tap_duration_ms = 350;
  double min_tap_width_ms = 20;      // at half depth
  double max_tap_width_ms = 120;     // also the longest return from the deepest point
  double max_tap_speed_mm_s = 1350;  // a faster step inside the dip is a tracking jump
  double min_double_tap_interval_ms = 100;
  double max_double_tap_interval_ms = 500;
  double refractory_ms = 1000;  // after a double tap or harvest trigger
  double pinch_on_strength = 0.85;
  double pinch_off_strength = 0.5;
};

// The index fingertip's offset from the palm along the palm normal, mm (grows as the finger
// bends toward the side the palm faces): the level taps are dips of. Empty when the frame's
// geometry is unusable.
std::optional<double> FingertipLevelMm(const HandState& hand);

// Parameters from `hand.gestures`.
GestureParams ToParams(const config::GestureConfig& config);

// Issues of `config` beyond the schema's bounds (min/max pairs ordered, the tap's width within
// its duration, pinch hysteresis ordered, harvest gesture specified); `field_prefix` is e.g.
// "hand.gestures".
std::vector<config::ConfigIssue> ValidateGestureConfig(const config::GestureConfig& config,
                                                       const std::string& field_prefix);

class GestureDetector {
 public:
  // Levels kept: the tap duration's worth up to this many frames (350 ms at 700 fps).
  static constexpr std::size_t kHistoryCapacity = 256;

  explicit GestureDetector(const GestureParams& params)
      : params_(params), history_(kHistoryCapacity) {}

  // Feeds one frame with a tracked hand; appends this frame's events to `events`. Returns
  // false (state untouched) when the timestamp is not after the previous frame's or the
  // hand's positions are not finite.
  bool Update(std::int64_t timestamp_us, const HandState& hand, GestureEvents* events);

  // The hand was lost (or replaced): a tap in progress and a pending first tap are cancelled.
  void HandLost();

  // The deepest dip in the recent levels below its line to now, mm (empty before a hand is
  // seen), whether or not it is a tap.
  std::optional<double> dip_depth_mm() const;

 private:
  struct LevelSample {
    std::int64_t timestamp_us;
    double level_mm;
  };
  // A dip below the line from history_[start] to the newest level.
  struct Dip {
    double depth_mm = 0;
    std::size_t peak = 0;  // index of its deepest level
  };
  enum class TapLevel : std::uint8_t { kNone, kPartner, kFull };
  // The strongest tap the recent levels show, and the time its line starts.
  struct TapFound {
    TapLevel level = TapLevel::kNone;
    std::int64_t start_us = 0;
  };

  // Index of the oldest level a tap may start at (within the tap duration, after the last tap).
  std::size_t FirstTapStart() const;
  Dip DeepestDip(std::size_t start) const;
  bool IsTap(std::size_t start, const Dip& dip, double max_step_speed_mm_s,
             double return_fraction) const;
  double HalfDepthWidthMs(std::size_t start, const Dip& dip) const;
  double BelowLineMm(std::size_t start, std::size_t i) const;
  double StepSpeedMmS(std::size_t i) const;  // from level i to level i + 1
  TapFound TapEndsNow() const;
  bool PairsWith(std::optional<std::int64_t> other_us, std::int64_t timestamp_us) const;
  void CompleteTap(std::int64_t timestamp_us, const TapFound& tap, GestureEvents* events);
  void EmitDoubleTap(std::int64_t timestamp_us, GestureEvents* events);
  void TrackPinch(std::int64_t timestamp_us, double strength, GestureEvents* events);
  void TriggerHarvest(std::int64_t timestamp_us, GestureEvents* events);
  bool InRefractory(std::int64_t timestamp_us) const;

  GestureParams params_;
  std::optional<std::int64_t> last_timestamp_us_;
  std::optional<std::int64_t> refractory_until_us_;
  RingBuffer<LevelSample> history_;             // recent index fingertip levels, oldest first
  std::optional<std::int64_t> last_tap_us_;     // a tap's completion: the next starts after it
  std::optional<std::int64_t> pending_tap_us_;  // completion of a first tap awaiting a second
  // First sight of a partner-only dip not yet paired (a full tap after it may pair with it).
  std::optional<std::int64_t> partner_us_;
  std::optional<bool> pinching_;  // empty until the hand's first frame
};

}  // namespace handpick::hand
