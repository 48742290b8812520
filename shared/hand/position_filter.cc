#include "shared/hand/position_filter.h"

namespace handpick::hand {

const char* ToString(SampleStatus status) {
  switch (status) {
    case SampleStatus::kAccepted:
      return "accepted";
    case SampleStatus::kRejectedNotFinite:
      return "rejected: non-finite position";
    case SampleStatus::kSkippedStale:
      return "skipped: timestamp not after the previous sample";
  }
  return "unknown";
}

FilterResult PositionFilter::Filter(std::int64_t timestamp_us, const Eigen::Vector3d& position_mm) {
  if (!position_mm.allFinite()) {
    ++counters_.rejected_not_finite;
    return {SampleStatus::kRejectedNotFinite, output_};
  }
  if (last_timestamp_us_ && timestamp_us <= *last_timestamp_us_) {
    ++counters_.skipped_stale;
    return {SampleStatus::kSkippedStale, output_};
  }
  const double dt_s =
      last_timestamp_us_ ? static_cast<double>(timestamp_us - *last_timestamp_us_) * 1e-6 : 0.0;
  last_timestamp_us_ = timestamp_us;
  output_ = Step(timestamp_us, dt_s, position_mm);
  ++counters_.accepted;
  return {SampleStatus::kAccepted, output_};
}

void PositionFilter::Reset() {
  last_timestamp_us_.reset();
  output_.reset();
  ResetState();
}

}  // namespace handpick::hand
