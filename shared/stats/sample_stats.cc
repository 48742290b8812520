#include "shared/stats/sample_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace handpick::stats {

SampleStats::SampleStats(std::size_t capacity) : capacity_(capacity) { values_.reserve(capacity); }

void SampleStats::Add(double value) {
  if (!std::isfinite(value)) return;
  if (values_.size() >= capacity_) {
    ++dropped_;
    return;
  }
  values_.push_back(value);
}

void SampleStats::Clear() {
  values_.clear();
  dropped_ = 0;
}

double Percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  const double rank = std::ceil(p / 100.0 * static_cast<double>(sorted.size()));
  const auto index = static_cast<std::size_t>(std::clamp(rank, 1.0, double(sorted.size()))) - 1;
  return sorted[index];
}

double NiceStep(double raw) {
  if (!(raw > 0)) return 1;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

namespace {

Summary SummarizeCopy(std::vector<double> sorted) {
  Summary s;
  s.count = sorted.size();
  if (sorted.empty()) return s;
  std::sort(sorted.begin(), sorted.end());
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(s.count);
  s.p50 = Percentile(sorted, 50);
  s.p90 = Percentile(sorted, 90);
  s.p99 = Percentile(sorted, 99);
  s.max = sorted.back();
  s.min = sorted.front();
  return s;
}

}  // namespace

Summary SampleStats::Summarize() const { return SummarizeCopy(values_); }

RecentSamples::RecentSamples(std::size_t capacity) : ring_(std::max<std::size_t>(capacity, 1)) {}

void RecentSamples::Add(double value) {
  if (!std::isfinite(value)) return;
  ring_[next_] = value;
  next_ = (next_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
}

Summary RecentSamples::Summarize() const {
  return SummarizeCopy(std::vector<double>(ring_.begin(), ring_.begin() + static_cast<long>(size_)));
}

}  // namespace handpick::stats
