#include "operator_station/tools/filter_metrics.h"

#include <algorithm>
#include <cmath>

namespace handpick::tools {
namespace {

bool StrictlyIncreasing(std::span<const std::int64_t> timestamps_us) {
  return std::adjacent_find(timestamps_us.begin(), timestamps_us.end(),
                            [](std::int64_t a, std::int64_t b) { return b <= a; }) ==
         timestamps_us.end();
}

// Pearson correlation of filtered(t_i) with reference(t_i - lag) over the samples where the
// shifted time lies inside the reference's span; empty with fewer than 3 such samples.
std::optional<double> ShiftedCorrelation(std::span<const std::int64_t> t_us,
                                         std::span<const Eigen::Vector3d> reference,
                                         std::span<const Eigen::Vector3d> filtered, double lag_us) {
  Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_r = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_ff = Eigen::Vector3d::Zero(), sum_rr = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_fr = Eigen::Vector3d::Zero();
  double count = 0;
  std::size_t j = 0;  // reference interval [j, j + 1] holding the shifted time
  for (std::size_t i = 0; i < t_us.size(); ++i) {
    const double shifted = static_cast<double>(t_us[i]) - lag_us;
    if (shifted < static_cast<double>(t_us.front()) || shifted > static_cast<double>(t_us.back())) {
      continue;
    }
    while (j + 1 < t_us.size() - 1 && static_cast<double>(t_us[j + 1]) < shifted) ++j;
    const double span = static_cast<double>(t_us[j + 1] - t_us[j]);
    const double a = std::clamp((shifted - static_cast<double>(t_us[j])) / span, 0.0, 1.0);
    const Eigen::Vector3d r = (1 - a) * reference[j] + a * reference[j + 1];
    sum_f += filtered[i];
    sum_r += r;
    sum_ff += filtered[i].cwiseProduct(filtered[i]);
    sum_rr += r.cwiseProduct(r);
    sum_fr += filtered[i].cwiseProduct(r);
    ++count;
  }
  if (count < 3) return std::nullopt;
  const double cov = (sum_fr - sum_f.cwiseProduct(sum_r) / count).sum();
  const double var_f = (sum_ff - sum_f.cwiseProduct(sum_f) / count).sum();
  const double var_r = (sum_rr - sum_r.cwiseProduct(sum_r) / count).sum();
  if (!(var_f > 0 && var_r > 0)) return std::nullopt;
  return cov / std::sqrt(var_f * var_r);
}

}  // namespace

std::optional<double> RmsStepMm(std::span<const Eigen::Vector3d> positions_mm) {
  if (positions_mm.size() < 2) return std::nullopt;
  double sum_sq = 0;
  for (std::size_t i = 1; i < positions_mm.size(); ++i) {
    sum_sq += (positions_mm[i] - positions_mm[i - 1]).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(positions_mm.size() - 1));
}

std::optional<double> RmsDeviationFromLocalMeanMm(std::span<const Eigen::Vector3d> positions_mm,
                                                  std::size_t half_window) {
  if (positions_mm.empty()) return std::nullopt;
  double sum_sq = 0;
  for (std::size_t i = 0; i < positions_mm.size(); ++i) {
    const std::size_t first = i > half_window ? i - half_window : 0;
    const std::size_t last = std::min(positions_mm.size() - 1, i + half_window);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t k = first; k <= last; ++k) mean += positions_mm[k];
    mean /= static_cast<double>(last - first + 1);
    sum_sq += (positions_mm[i] - mean).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(positions_mm.size()));
}

std::optional<double> EstimateLagMs(std::span<const std::int64_t> timestamps_us,
                                    std::span<const Eigen::Vector3d> reference_mm,
                                    std::span<const Eigen::Vector3d> filtered_mm,
                                    const LagSearch& search) {
  if (timestamps_us.size() != reference_mm.size() || timestamps_us.size() != filtered_mm.size() ||
      timestamps_us.size() < 3 || !StrictlyIncreasing(timestamps_us) || !(search.step_ms > 0)) {
    return std::nullopt;
  }
  const auto steps = static_cast<long>(std::floor(search.max_lag_ms / search.step_ms));
  std::optional<double> best_lag_ms;
  double best_correlation = -2;
  for (long k = -steps; k <= steps; ++k) {
    const double lag_ms = static_cast<double>(k) * search.step_ms;
    const auto correlation =
        ShiftedCorrelation(timestamps_us, reference_mm, filtered_mm, lag_ms * 1e3);
    if (!correlation) continue;
    // Ties go to the smallest |lag|, so a flat correlation does not report a spurious lag.
    const bool better = *correlation > best_correlation + 1e-12;
    const bool tie_nearer = *correlation > best_correlation - 1e-12 && best_lag_ms &&
                            std::abs(lag_ms) < std::abs(*best_lag_ms);
    if (better || tie_nearer) {
      best_correlation = std::max(best_correlation, *correlation);
      best_lag_ms = lag_ms;
    }
  }
  return best_lag_ms;
}

std::optional<double> OvershootMm(std::span<const Eigen::Vector3d> response_mm,
                                  const Eigen::Vector3d& start_mm, const Eigen::Vector3d& end_mm) {
  const Eigen::Vector3d step_mm = end_mm - start_mm;
  if (!(step_mm.norm() > 0)) return std::nullopt;
  const Eigen::Vector3d direction = step_mm.normalized();
  double overshoot_mm = 0;
  for (const Eigen::Vector3d& p : response_mm) {
    overshoot_mm = std::max(overshoot_mm, (p - end_mm).dot(direction));
  }
  return overshoot_mm;
}

}  // namespace handpick::tools
