#include "operator_station/tools/lwlr_centered.h"

#include <cstddef>
#include <cstdint>

#include "shared/hand/weighted_line_fit.h"

namespace handpick::tools {
namespace {

// Named apart from the same check in seed_centred_real_time.cc: a unity build joins the two.
bool TimestampsIncrease(std::span<const hand::TimedPosition> samples) {
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].timestamp_us <= samples[i - 1].timestamp_us) return false;
  }
  return true;
}

}  // namespace

bool SmoothLwlrCentered(std::span<const hand::TimedPosition> samples, double tau_ms,
                        double half_window_ms, std::span<Eigen::Vector3d> smoothed_mm) {
  if (samples.size() != smoothed_mm.size() || !TimestampsIncrease(samples)) return false;
  const double tau_s = tau_ms * 1e-3;
  const auto half_window_us = static_cast<std::int64_t>(half_window_ms * 1e3);
  std::size_t first = 0;  // first sample inside the window of the current centre
  for (std::size_t centre = 0; centre < samples.size(); ++centre) {
    const std::int64_t t_us = samples[centre].timestamp_us;
    while (t_us - samples[first].timestamp_us > half_window_us) ++first;
    hand::WeightedLineFit fit;
    for (std::size_t i = first;
         i < samples.size() && samples[i].timestamp_us - t_us <= half_window_us; ++i) {
      const double dt_s = static_cast<double>(samples[i].timestamp_us - t_us) * 1e-6;
      fit.Add(dt_s, hand::GaussianWeight(dt_s, tau_s), samples[i].position_mm);
    }
    smoothed_mm[centre] = fit.Value().value_or(samples[centre].position_mm);
  }
  return true;
}

}  // namespace handpick::tools
