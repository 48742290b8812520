#include "operator_station/sources/scripted_operator.h"

#include <cmath>
#include <numbers>

namespace handpick::sources {
namespace {

constexpr std::int64_t kVelocityStepUs = 1000;  // central-difference step for velocities
constexpr std::uint64_t kNoiseStream = 0x9E3779B97F4A7C15ULL;  // noise RNG apart from the plan's

// Fingertip offsets from the palm of a right hand held flat, palm down, fingers pointing away
// from the user (-z), mm: thumb … pinky.
constexpr double kRightFingerOffsetsMm[hand::kFingerCount][3] = {
    {-45, 10, -35}, {-22, 5, -90}, {0, 5, -95}, {20, 5, -88}, {38, 3, -70}};

// Noise standard deviation so that tremor and noise together have range / 6 as deviation:
// about the expected peak-to-peak of 500 Gaussian samples (5 s at 110 fps) is 6 σ.
Eigen::Vector3d NoiseSigma(const ScriptedOperatorOptions& options) {
  Eigen::Vector3d sigma;
  const double tremor_variance = options.tremor_amplitude_mm * options.tremor_amplitude_mm / 2;
  for (int axis = 0; axis < 3; ++axis) {
    const double total = options.static_range_mm[axis] / 6;
    sigma[axis] = std::sqrt(std::max(0.0, total * total - tremor_variance));
  }
  return sigma;
}

}  // namespace

ScriptedOperator::ScriptedOperator(ScriptedOperatorOptions options)
    : options_(std::move(options)),
      plan_(options_),
      pacer_(options_.realtime),
      noise_rng_(options_.seed ^ kNoiseStream),
      noise_sigma_mm_(NoiseSigma(options_)) {
  const double mirror = options_.side == hand::HandSide::kLeft ? -1 : 1;
  for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
    finger_offsets_mm_[f] =
        Eigen::Vector3d(mirror * kRightFingerOffsetsMm[f][0], kRightFingerOffsetsMm[f][1],
                        kRightFingerOffsetsMm[f][2]);
  }
  health_.connected = true;
}

std::string ScriptedOperator::Describe() const {
  return "scripted operator (seed " + std::to_string(options_.seed) + ", " +
         std::to_string(plan_.fruits_mm().size()) + " fruits, " +
         std::to_string(options_.frame_rate_hz) + " fps" +
         (options_.realtime ? ", realtime" : ", fast") + (options_.loop ? ", loop)" : ")");
}

SourceStatus ScriptedOperator::Next(hand::HandFrame* out, std::chrono::microseconds timeout) {
  auto t_us = static_cast<std::int64_t>(
      std::llround(static_cast<double>(frame_index_) * 1e6 / options_.frame_rate_hz));
  if (t_us > plan_.duration_us()) {
    if (!options_.loop) {
      health_.state = SourceState::kEnded;
      return SourceStatus::kEnd;
    }
    ++cycle_;
    frame_index_ = 1;  // frame 0 of the new pass is the last frame of the previous one's time
    t_us = static_cast<std::int64_t>(std::llround(1e6 / options_.frame_rate_hz));
  }
  // Frames spent waiting shift every later timestamp; script time stands still meanwhile.
  const std::int64_t timestamp_us =
      cycle_ * plan_.duration_us() +
      static_cast<std::int64_t>(std::llround(static_cast<double>(frame_index_ + waited_frames_) *
                                             1e6 / options_.frame_rate_hz));
  if (!pacer_.WaitUntilDue(timestamp_us, timeout)) return SourceStatus::kNoFrame;
  const ScriptedSample sample = plan_.Sample(t_us);
  out->frame_id = frames_total_ + 1;
  out->timestamp_us = timestamp_us;
  out->receive_time_us = SteadyNowUs();
  out->hand.reset();
  if (sample.hand_present && !hand_was_present_) {
    ++hand_id_;  // the tracker gives a re-entering hand a new id
    visible_since_us_ = timestamp_us;
  }
  hand_was_present_ = sample.hand_present;
  if (sample.hand_present) FillHand(sample, t_us, timestamp_us, &out->hand.emplace());
  truth_ = {timestamp_us,
            t_us,
            cycle_,
            sample.hand_present,
            sample.palm_mm,
            sample.palm_mm + finger_offsets_mm_[1] - Eigen::Vector3d(0, sample.index_dip_mm, 0),
            sample.fruit_index,
            sample.tapping};
  if (waiting_ || HoldBeforeTap(sample, t_us)) {
    ++waited_frames_;
  } else {
    ++frame_index_;
    if (tapping_before_ && !sample.tapping) last_tap_end_us_ = t_us;
    tapping_before_ = sample.tapping;
  }
  ++frames_total_;
  ++health_.frames_delivered;
  health_.state = SourceState::kStreaming;
  return SourceStatus::kFrame;
}

bool ScriptedOperator::HoldBeforeTap(const ScriptedSample& sample, std::int64_t t_us) {
  // Only the first tap of a double tap: the second follows it within the double-tap interval.
  const bool first_tap = t_us - last_tap_end_us_ > kDoubleTapGapUs;
  const bool tap_starts = sample.tapping && !tapping_before_ && first_tap;
  const auto max_frames = static_cast<std::int64_t>(
      std::llround(static_cast<double>(kMaxTapWaitUs) * 1e-6 * options_.frame_rate_hz));
  if (tap_starts && arm_moving_ && tap_wait_frames_ < max_frames) {
    ++tap_wait_frames_;
    return true;
  }
  if (!tap_starts) tap_wait_frames_ = 0;
  return false;
}

Eigen::Vector3d ScriptedOperator::SmoothPalm(const ScriptedSample& sample,
                                             std::int64_t t_us) const {
  const double t_s = static_cast<double>(t_us) * 1e-6;
  Eigen::Vector3d palm = sample.palm_mm;
  palm.y() -= options_.palm_tap_follow_fraction * sample.index_dip_mm;
  for (int axis = 0; axis < 3; ++axis) {
    palm[axis] += options_.tremor_amplitude_mm *
                  std::sin(2 * std::numbers::pi * plan_.tremor_hz()[axis] * t_s +
                           plan_.tremor_phase_rad()[axis]);
  }
  return palm;
}

void ScriptedOperator::FillHand(const ScriptedSample& sample, std::int64_t t_us,
                                std::int64_t timestamp_us, hand::HandState* hand) {
  const ScriptedSample before = plan_.Sample(std::max<std::int64_t>(t_us - kVelocityStepUs, 0));
  const ScriptedSample after = plan_.Sample(t_us + kVelocityStepUs);
  const double dt_s = static_cast<double>(2 * kVelocityStepUs) * 1e-6;
  const Eigen::Vector3d palm = SmoothPalm(sample, t_us);
  const Eigen::Vector3d palm_velocity =
      (SmoothPalm(after, t_us + kVelocityStepUs) - SmoothPalm(before, t_us - kVelocityStepUs)) /
      dt_s;
  hand->id = hand_id_;
  hand->side = options_.side;
  hand->palm_position_mm = palm + Noise();
  hand->palm_velocity_mm_s = palm_velocity;
  hand->palm_normal = Eigen::Vector3d(0, -1, 0);
  hand->direction = Eigen::Vector3d(0, 0, -1);
  hand->visible_time_us = timestamp_us - visible_since_us_;
  const double dip_rate = (after.index_dip_mm - before.index_dip_mm) / dt_s;
  for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
    hand::FingerState& finger = hand->fingers[f];
    finger.tip_position_mm = palm + finger_offsets_mm_[f] + Noise();
    finger.tip_velocity_mm_s = palm_velocity;
    finger.extended = true;
  }
  hand::FingerState& index = hand->fingers[static_cast<std::size_t>(hand::Finger::kIndex)];
  const double relative_dip = (1 - options_.palm_tap_follow_fraction) * sample.index_dip_mm;
  index.tip_position_mm.y() -= relative_dip;
  index.tip_velocity_mm_s.y() -= (1 - options_.palm_tap_follow_fraction) * dip_rate;
}

Eigen::Vector3d ScriptedOperator::Noise() {
  return Eigen::Vector3d(noise_sigma_mm_.x() * unit_normal_(noise_rng_),
                         noise_sigma_mm_.y() * unit_normal_(noise_rng_),
                         noise_sigma_mm_.z() * unit_normal_(noise_rng_));
}

}  // namespace handpick::sources
