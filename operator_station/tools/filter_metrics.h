// Filter evaluation metrics as pure functions over recorded or synthetic position series:
// jitter (while the hand holds still), lag against a reference, and overshoot on steps.
// Offline tools (filter tuning over recordings) call these; nothing here runs per frame.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace handpick::tools {

// Jitter as the RMS of the frame-to-frame displacement length, mm; empty below 2 samples.
std::optional<double> RmsStepMm(std::span<const Eigen::Vector3d> positions_mm);

// Jitter as the RMS distance of each sample from the mean of the samples within
// ±`half_window` of it (the window shrinks at the ends), mm; empty when `positions_mm` is
// empty.
std::optional<double> RmsDeviationFromLocalMeanMm(std::span<const Eigen::Vector3d> positions_mm,
                                                  std::size_t half_window);

// Where the lag search looks: lags from -max_lag_ms to +max_lag_ms in steps of step_ms.
struct LagSearch {
  double max_lag_ms = 200;
  double step_ms = 1;
};

// How much `filtered` lags `reference` (both sampled at `timestamps_us`, increasing), ms: the
// lag L that maximises the correlation (over all axes, means removed) of filtered(t) with
// reference(t - L), the reference linearly interpolated between samples. Positive = behind.
// Empty when the sizes differ, timestamps do not increase, or the signals do not vary.
std::optional<double> EstimateLagMs(std::span<const std::int64_t> timestamps_us,
                                    std::span<const Eigen::Vector3d> reference_mm,
                                    std::span<const Eigen::Vector3d> filtered_mm,
                                    const LagSearch& search = {});

// How far the `response` to a step from `start_mm` to `end_mm` goes past `end_mm` along the
// step's direction, mm (0 when it never passes it); empty when start and end coincide.
std::optional<double> OvershootMm(std::span<const Eigen::Vector3d> response_mm,
                                  const Eigen::Vector3d& start_mm, const Eigen::Vector3d& end_mm);

}  // namespace handpick::tools
