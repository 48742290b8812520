// A deterministic, seeded synthetic operator for demos and tests: minimum-jerk reaches to
// each fruit (Fitts-like durations), pauses, an index-finger double tap at each fruit,
// physiological tremor, sensor noise of the seed's Table 3 size, and occasional hand loss.
// Every frame comes with its ground truth; the script's events label taps and losses.
#pragma once

#include <array>
#include <random>
#include <string>
#include <vector>

#include "operator_station/sources/frame_pacer.h"
#include "operator_station/sources/hand_source_interface.h"
#include "operator_station/sources/scripted_operator_options.h"
#include "operator_station/sources/scripted_plan.h"

namespace handpick::sources {

// The noise-free truth of the frame last delivered.
struct ScriptedTruth {
  std::int64_t timestamp_us = 0;    // equals the frame's timestamp
  std::int64_t script_time_us = 0;  // time inside the current pass of the script
  int cycle = 0;                    // pass of the script (loop)
  bool hand_present = false;
  Eigen::Vector3d palm_position_mm = Eigen::Vector3d::Zero();  // without tremor or noise
  Eigen::Vector3d index_tip_mm = Eigen::Vector3d::Zero();      // without tremor or noise
  int fruit_index = -1;  // the fruit being reached or worked at, -1 at home
  bool tapping = false;
};

class ScriptedOperator final : public HandSourceInterface {
 public:
  explicit ScriptedOperator(ScriptedOperatorOptions options);

  SourceStatus Next(hand::HandFrame* out, std::chrono::microseconds timeout) override;
  SourceHealth Health() const override { return health_; }
  std::string Describe() const override;

  // While the robot is busy, the operator holds still where the script is (sensor noise
  // continues, script time stands still, timestamps go on): a closed-loop operator who waits
  // for the robot to finish a pick before reaching for the next fruit.
  void SetRobotBusy(bool busy) override { waiting_ = busy; }
  // Before each double tap the operator holds still at the fruit until the arm has arrived
  // (at most kMaxTapWaitUs, as a person would then tap anyway): a tap while the arm still
  // approaches would ask for a pick where the arm is not yet.
  void SetArmMoving(bool moving) override { arm_moving_ = moving; }
  static constexpr std::int64_t kMaxTapWaitUs = 3'000'000;
  // Longer than any gap between the two taps of one double tap.
  static constexpr std::int64_t kDoubleTapGapUs = 1'000'000;
  bool waiting() const { return waiting_; }
  std::uint32_t FruitsToPick() const override {
    return static_cast<std::uint32_t>(plan_.fruits_mm().size());
  }

  // Ground truth of the frame last delivered by Next().
  const ScriptedTruth& truth() const { return truth_; }
  // The labelled intervals of one pass of the script, in script time (add
  // cycle × script_duration_us() for later passes), in the order they were planned.
  const std::vector<ScriptedEvent>& events() const { return plan_.events(); }
  const std::vector<Eigen::Vector3d>& fruits_mm() const { return plan_.fruits_mm(); }
  std::int64_t script_duration_us() const { return plan_.duration_us(); }
  // Standard deviation of the Gaussian sensor noise on each axis, mm.
  const Eigen::Vector3d& sensor_noise_sigma_mm() const { return noise_sigma_mm_; }

 private:
  // Palm (with tremor, without noise) and index dip at script time t.
  Eigen::Vector3d SmoothPalm(const ScriptedSample& sample, std::int64_t t_us) const;
  void FillHand(const ScriptedSample& sample, std::int64_t t_us, std::int64_t timestamp_us,
                hand::HandState* hand);
  Eigen::Vector3d Noise();
  // True while this frame, the first of a tap, is held for the arm (SetArmMoving).
  bool HoldBeforeTap(const ScriptedSample& sample, std::int64_t t_us);

  ScriptedOperatorOptions options_;
  ScriptedPlan plan_;
  FramePacer pacer_;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  Eigen::Vector3d noise_sigma_mm_;
  std::array<Eigen::Vector3d, hand::kFingerCount> finger_offsets_mm_{};
  std::int64_t frame_index_ = 0;  // within the current pass
  std::int64_t waited_frames_ = 0;  // frames delivered while waiting, over all passes
  bool waiting_ = false;
  bool arm_moving_ = false;
  bool tapping_before_ = false;  // the script's last advanced frame was in a tap
  std::int64_t last_tap_end_us_ = -kDoubleTapGapUs - 1;  // script time the last tap ended
  std::int64_t tap_wait_frames_ = 0;                     // frames held before the current tap
  std::int64_t frames_total_ = 0;
  int cycle_ = 0;
  bool hand_was_present_ = false;
  std::int32_t hand_id_ = 0;           // tracker-like id, new at each re-entry
  std::int64_t visible_since_us_ = 0;  // timestamp when the hand last came into view
  ScriptedTruth truth_;
  SourceHealth health_;
};

}  // namespace handpick::sources
