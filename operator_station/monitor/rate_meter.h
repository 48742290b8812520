// The rate of a stream from its senders' own timestamps: (n - 1) samples over the span
// between the earliest and the latest timestamp. Independent of when the monitor joined and
// of clock offsets between machines (one sender's clock only). Pure, no allocation.
#pragma once

#include <cstdint>

namespace handpick::monitor {

class RateMeter {
 public:
  void Add(std::int64_t time_us);
  std::uint64_t count() const { return count_; }
  // Hz; 0 with fewer than two samples or an empty span.
  double RateHz() const;

 private:
  std::uint64_t count_ = 0;
  std::int64_t first_us_ = 0;
  std::int64_t last_us_ = 0;
};

}  // namespace handpick::monitor
