#include "operator_station/monitor/rate_meter.h"

#include <algorithm>

namespace handpick::monitor {

void RateMeter::Add(std::int64_t time_us) {
  first_us_ = count_ == 0 ? time_us : std::min(first_us_, time_us);
  last_us_ = count_ == 0 ? time_us : std::max(last_us_, time_us);
  ++count_;
}

double RateMeter::RateHz() const {
  const std::int64_t span_us = last_us_ - first_us_;
  if (count_ < 2 || span_us <= 0) return 0.0;
  return static_cast<double>(count_ - 1) * 1e6 / static_cast<double>(span_us);
}

}  // namespace handpick::monitor
