#include "operator_station/tools/seed_centred_real_time.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "shared/hand/weighted_line_fit.h"

namespace handpick::tools {
namespace {

bool StrictlyIncreasing(std::span<const hand::TimedPosition> samples) {
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].timestamp_us <= samples[i - 1].timestamp_us) return false;
  }
  return true;
}

}  // namespace

bool SeedCentredRealTime(std::span<const hand::TimedPosition> samples,
                         const SeedCentredOptions& options, std::span<Eigen::Vector3d> delayed_mm) {
  if (samples.size() != delayed_mm.size() || !StrictlyIncreasing(samples)) return false;
  const double tau_s = options.tau_ms * 1e-3;
  const auto half_window_us = static_cast<std::int64_t>(options.half_window_ms * 1e3);
  std::size_t first = 0;  // first sample inside the window of the current centre
  for (std::size_t now = 0; now < samples.size(); ++now) {
    const std::int64_t centre_us =
        std::max(samples[now].timestamp_us - half_window_us, samples.front().timestamp_us);
    while (centre_us - samples[first].timestamp_us > half_window_us) ++first;
    hand::WeightedLineFit fit;
    for (std::size_t i = first; i <= now && samples[i].timestamp_us - centre_us <= half_window_us;
         ++i) {
      const double dt_s = static_cast<double>(samples[i].timestamp_us - centre_us) * 1e-6;
      fit.Add(dt_s, hand::GaussianWeight(dt_s, tau_s), samples[i].position_mm);
    }
    // The sample at or just after the centre has weight > 0, so the fit has a value.
    delayed_mm[now] = fit.Value().value_or(samples[now].position_mm);
  }
  return true;
}

}  // namespace handpick::tools
