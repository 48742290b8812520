// Settings of the scripted operator, as plain values (config::ScriptedOperatorConfig converted
// by the factory; see hand.proto for each field's meaning and the seed's figures).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shared/hand/hand_frame.h"

namespace handpick::sources {

// A closed interval [min, max] a value is drawn from uniformly.
struct UniformRange {
  double min = 0;
  double max = 0;
};

struct ScriptedOperatorOptions {
  std::uint64_t seed = 1;
  double frame_rate_hz = 110;
  bool realtime = true;
  bool loop = false;
  hand::HandSide side = hand::HandSide::kRight;
  std::vector<Eigen::Vector3d> fruits_mm;  // visited in order; empty = drawn from the seed
  std::size_t fruit_count = 6;             // drawn when fruits_mm is empty
  Eigen::Vector3d region_center_mm = Eigen::Vector3d(0, 200, 0);      // where drawn fruits lie
  Eigen::Vector3d region_size_mm = Eigen::Vector3d(188, 117.6, 188);  // x, y, z extent
  double fitts_intercept_s = 0.25;
  double fitts_slope_s_per_bit = 0.15;
  double fitts_target_width_mm = 20;
  UniformRange pause_before_tap_s{0.3, 0.6};
  UniformRange pause_after_tap_s{0.3, 0.6};
  UniformRange tap_depth_mm{15, 25};
  UniformRange tap_duration_s{0.12, 0.20};
  UniformRange tap_gap_s{0.10, 0.25};
  double palm_tap_follow_fraction = 0.08;
  UniformRange tremor_hz{8, 12};
  double tremor_amplitude_mm = 0.15;
  Eigen::Vector3d static_range_mm = Eigen::Vector3d(2.0, 1.9, 1.4);  // seed Table 3, x y z
  double hand_loss_probability = 0.2;
  UniformRange hand_loss_s{0.2, 0.8};
  double start_hold_s = 0.5;
};

}  // namespace handpick::sources
