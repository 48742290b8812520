// Summary statistics of a bounded series of samples (latencies, durations): count, mean,
// percentiles and maximum. Storage is reserved at construction; Add() never allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace handpick::stats {

struct Summary {
  std::size_t count = 0;
  double mean = 0;
  double p50 = 0;
  double p90 = 0;
  double p99 = 0;
  double max = 0;
  double min = 0;
};

class SampleStats {
 public:
  // Keeps the first `capacity` samples; later ones are counted in dropped() only.
  explicit SampleStats(std::size_t capacity = 1 << 20);

  void Add(double value);
  void Clear();
  std::size_t size() const { return values_.size(); }
  std::uint64_t dropped() const { return dropped_; }

  // Nearest-rank percentiles over the kept samples (sorts a copy; not for the hot path).
  Summary Summarize() const;

 private:
  std::size_t capacity_;
  std::vector<double> values_;
  std::uint64_t dropped_ = 0;
};

// The nearest-rank percentile `p` (0–100) of sorted `values`; 0 when empty.
double Percentile(const std::vector<double>& sorted, double p);

// 1, 2 or 5 times a power of ten, at least `raw`: tick steps and bin widths people read easily.
double NiceStep(double raw);

// The last `capacity` samples only, for live displays: summarising costs the window, not the
// whole session. Storage is reserved at construction.
class RecentSamples {
 public:
  explicit RecentSamples(std::size_t capacity = 512);

  void Add(double value);
  Summary Summarize() const;

 private:
  std::vector<double> ring_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

}  // namespace handpick::stats
