// The noise-free script of the scripted operator: where the palm is, when the index finger
// taps and when the hand is out of view, as pure functions of time. Built once from the seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "operator_station/sources/scripted_operator_options.h"

namespace handpick::sources {

// A labelled interval of the script, for tests and evaluation (times in script µs).
enum class ScriptedEventKind : std::uint8_t {
  kReach,      // a minimum-jerk movement toward fruit_index
  kHandLoss,   // the hand is out of the sensor's view
  kTap,        // one index-finger tap (down and back up)
  kDoubleTap,  // start of the first tap to end (completion) of the second
};
struct ScriptedEvent {
  ScriptedEventKind kind = ScriptedEventKind::kReach;
  std::int64_t start_us = 0;
  std::int64_t end_us = 0;
  int fruit_index = -1;
};

// The script's state at one instant.
struct ScriptedSample {
  Eigen::Vector3d palm_mm = Eigen::Vector3d::Zero();  // noise- and tremor-free palm
  double index_dip_mm = 0;   // how far the index tip is below its rest pose
  bool hand_present = true;  // false inside a hand-loss interval
  int fruit_index = -1;      // the fruit being reached or worked at
  bool tapping = false;
};

// Minimum-jerk position profile 10τ³ − 15τ⁴ + 6τ⁵ for τ ∈ [0, 1] (clamped outside).
double MinimumJerk(double tau);

class ScriptedPlan {
 public:
  explicit ScriptedPlan(const ScriptedOperatorOptions& options);

  // The script at `t_us` ∈ [0, duration_us()]. Pure; does not allocate.
  ScriptedSample Sample(std::int64_t t_us) const;

  std::int64_t duration_us() const { return duration_us_; }
  const std::vector<Eigen::Vector3d>& fruits_mm() const { return fruits_mm_; }
  const std::vector<ScriptedEvent>& events() const { return events_; }
  // Tremor frequency of each axis, Hz, and phase, rad (drawn from the seed).
  const Eigen::Vector3d& tremor_hz() const { return tremor_hz_; }
  const Eigen::Vector3d& tremor_phase_rad() const { return tremor_phase_rad_; }

 private:
  struct Movement {  // the palm goes from `from` to `to` with a minimum-jerk profile
    std::int64_t start_us;
    std::int64_t end_us;
    Eigen::Vector3d from;
    Eigen::Vector3d to;
    int fruit_index;
  };
  struct Interval {
    std::int64_t start_us;
    std::int64_t end_us;
    double depth_mm;  // taps only
  };

  void DrawFruits(const ScriptedOperatorOptions& options, std::mt19937_64& rng);
  // Appends the reach to fruit `index`, its taps and pauses, starting at time_us_.
  void AddVisit(const ScriptedOperatorOptions& options, int index, std::mt19937_64& rng);
  // Appends a reach from the current palm position to `to`; returns its end time.
  std::int64_t AddReach(const ScriptedOperatorOptions& options, const Eigen::Vector3d& to,
                        int fruit_index);
  void AddHold(std::int64_t until_us, int fruit_index);
  // Appends a hand loss inside [start_us, end_us) with the configured chance; its end or 0.
  std::int64_t MaybeAddLoss(const ScriptedOperatorOptions& options, std::int64_t start_us,
                            std::int64_t end_us, int fruit_index, std::mt19937_64& rng);
  std::int64_t AddTap(const ScriptedOperatorOptions& options, std::int64_t start_us,
                      int fruit_index, std::mt19937_64& rng);

  std::vector<Eigen::Vector3d> fruits_mm_;
  std::vector<Movement> movements_;  // contiguous, sorted, covering [0, duration]
  std::vector<Interval> taps_;
  std::vector<Interval> losses_;
  std::vector<ScriptedEvent> events_;
  Eigen::Vector3d tremor_hz_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tremor_phase_rad_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_mm_ = Eigen::Vector3d::Zero();  // palm at time_us_ while building
  std::int64_t time_us_ = 0;
  std::int64_t duration_us_ = 0;
};

}  // namespace handpick::sources
