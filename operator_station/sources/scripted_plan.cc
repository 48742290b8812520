#include "operator_station/sources/scripted_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handpick::sources {
namespace {

constexpr double kMinFruitSpacingMm = 30;   // consecutive drawn fruits are at least this apart
constexpr double kVisibleBeforeTapS = 0.3;  // the hand is in view this long before a tap
constexpr double kFinalHoldS = 0.3;

std::int64_t Us(double seconds) { return static_cast<std::int64_t>(std::llround(seconds * 1e6)); }

double Draw(const UniformRange& range, std::mt19937_64& rng) {
  return std::uniform_real_distribution<double>(range.min, std::max(range.min, range.max))(rng);
}

// The last interval (of a sorted list) starting at or before `t_us`, or nullptr.
template <typename T>
const T* LastStartingBy(const std::vector<T>& items, std::int64_t t_us) {
  const auto it = std::upper_bound(items.begin(), items.end(), t_us,
                                   [](std::int64_t t, const T& item) { return t < item.start_us; });
  return it == items.begin() ? nullptr : &*std::prev(it);
}

}  // namespace

double MinimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10 + t * (-15 + 6 * t));
}

ScriptedPlan::ScriptedPlan(const ScriptedOperatorOptions& options) {
  std::mt19937_64 rng(options.seed);
  for (int axis = 0; axis < 3; ++axis) {
    tremor_hz_[axis] = Draw(options.tremor_hz, rng);
    tremor_phase_rad_[axis] = Draw({0, 2 * std::numbers::pi}, rng);
  }
  DrawFruits(options, rng);
  position_mm_ = options.region_center_mm;
  AddHold(Us(options.start_hold_s), -1);
  for (int i = 0; i < static_cast<int>(fruits_mm_.size()); ++i) AddVisit(options, i, rng);
  AddReach(options, options.region_center_mm, -1);  // back home, so a loop is seamless
  AddHold(time_us_ + Us(kFinalHoldS), -1);
  duration_us_ = time_us_;
}

void ScriptedPlan::DrawFruits(const ScriptedOperatorOptions& options, std::mt19937_64& rng) {
  if (!options.fruits_mm.empty()) {
    fruits_mm_ = options.fruits_mm;
    return;
  }
  Eigen::Vector3d previous = options.region_center_mm;
  for (std::size_t i = 0; i < options.fruit_count; ++i) {
    Eigen::Vector3d fruit = previous;
    for (int attempt = 0; attempt < 20 && (fruit - previous).norm() < kMinFruitSpacingMm;
         ++attempt) {
      for (int axis = 0; axis < 3; ++axis) {
        const double half = options.region_size_mm[axis] / 2;
        fruit[axis] = options.region_center_mm[axis] + Draw({-half, half}, rng);
      }
    }
    fruits_mm_.push_back(fruit);
    previous = fruit;
  }
}

void ScriptedPlan::AddVisit(const ScriptedOperatorOptions& options, int index,
                            std::mt19937_64& rng) {
  const std::int64_t reach_start = time_us_;
  const std::int64_t reach_end = AddReach(options, fruits_mm_[index], index);
  const std::int64_t loss_end = MaybeAddLoss(options, reach_start, reach_end, index, rng);
  const std::int64_t first_tap = std::max(reach_end + Us(Draw(options.pause_before_tap_s, rng)),
                                          loss_end + Us(kVisibleBeforeTapS));
  const std::int64_t first_end = AddTap(options, first_tap, index, rng);
  const std::int64_t second_end =
      AddTap(options, first_end + Us(Draw(options.tap_gap_s, rng)), index, rng);
  events_.push_back({ScriptedEventKind::kDoubleTap, first_tap, second_end, index});
  AddHold(second_end + Us(Draw(options.pause_after_tap_s, rng)), index);
}

std::int64_t ScriptedPlan::AddReach(const ScriptedOperatorOptions& options,
                                    const Eigen::Vector3d& to, int fruit_index) {
  const double distance_mm = (to - position_mm_).norm();
  const double bits = std::log2(distance_mm / options.fitts_target_width_mm + 1);
  const double duration_s = options.fitts_intercept_s + options.fitts_slope_s_per_bit * bits;
  const std::int64_t end_us = time_us_ + std::max<std::int64_t>(Us(duration_s), 1);
  movements_.push_back({time_us_, end_us, position_mm_, to, fruit_index});
  if (fruit_index >= 0)
    events_.push_back({ScriptedEventKind::kReach, time_us_, end_us, fruit_index});
  position_mm_ = to;
  time_us_ = end_us;
  return end_us;
}

void ScriptedPlan::AddHold(std::int64_t until_us, int fruit_index) {
  if (until_us <= time_us_) return;
  movements_.push_back({time_us_, until_us, position_mm_, position_mm_, fruit_index});
  time_us_ = until_us;
}

std::int64_t ScriptedPlan::MaybeAddLoss(const ScriptedOperatorOptions& options,
                                        std::int64_t start_us, std::int64_t end_us, int fruit_index,
                                        std::mt19937_64& rng) {
  const bool lost = std::bernoulli_distribution(options.hand_loss_probability)(rng);
  const double where = Draw({0.1, 0.6}, rng);
  const std::int64_t length_us = Us(Draw(options.hand_loss_s, rng));
  if (!lost || length_us <= 0) return 0;
  const auto loss_start =
      start_us + static_cast<std::int64_t>(where * static_cast<double>(end_us - start_us));
  losses_.push_back({loss_start, loss_start + length_us, 0});
  events_.push_back(
      {ScriptedEventKind::kHandLoss, loss_start, loss_start + length_us, fruit_index});
  return loss_start + length_us;
}

std::int64_t ScriptedPlan::AddTap(const ScriptedOperatorOptions& options, std::int64_t start_us,
                                  int fruit_index, std::mt19937_64& rng) {
  AddHold(start_us, fruit_index);
  const double depth_mm = Draw(options.tap_depth_mm, rng);
  const std::int64_t end_us =
      start_us + std::max<std::int64_t>(Us(Draw(options.tap_duration_s, rng)), 1);
  taps_.push_back({start_us, end_us, depth_mm});
  events_.push_back({ScriptedEventKind::kTap, start_us, end_us, fruit_index});
  AddHold(end_us, fruit_index);
  return end_us;
}

ScriptedSample ScriptedPlan::Sample(std::int64_t t_us) const {
  ScriptedSample sample;
  const Movement* movement = LastStartingBy(movements_, t_us);
  if (movement == nullptr) movement = &movements_.front();
  const double span = static_cast<double>(movement->end_us - movement->start_us);
  const double tau = static_cast<double>(t_us - movement->start_us) / span;
  sample.palm_mm = movement->from + (movement->to - movement->from) * MinimumJerk(tau);
  sample.fruit_index = movement->fruit_index;
  if (const Interval* tap = LastStartingBy(taps_, t_us); tap && t_us < tap->end_us) {
    const double s = static_cast<double>(t_us - tap->start_us) /
                     static_cast<double>(tap->end_us - tap->start_us);
    sample.index_dip_mm = tap->depth_mm * (1 - std::cos(2 * std::numbers::pi * s)) / 2;
    sample.tapping = true;
  }
  if (const Interval* loss = LastStartingBy(losses_, t_us))
    sample.hand_present = t_us >= loss->end_us;
  return sample;
}

}  // namespace handpick::sources
