// The interface of every palm-position filter: a stream of timestamped 3-D positions in, a
// filtered position out. The base class guards the stream (non-finite samples are rejected,
// stale or duplicate timestamps skipped, both counted) so each filter only sees clean input.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

namespace handpick::hand {

// What a filter did with one sample.
enum class SampleStatus : std::uint8_t {
  kAccepted,           // the sample was filtered
  kRejectedNotFinite,  // a coordinate was NaN or infinite; state untouched
  kSkippedStale,       // timestamp not after the previous accepted one; state untouched
};

// Readable name of a status, for logs.
const char* ToString(SampleStatus status);

// The outcome of one sample: the status and the filter's current output (the previous output
// when the sample was refused; empty before the first accepted sample after a reset).
struct FilterResult {
  SampleStatus status = SampleStatus::kAccepted;
  std::optional<Eigen::Vector3d> position_mm;
};

// Samples refused since construction (resets do not clear them).
struct FilterCounters {
  std::uint64_t accepted = 0;
  std::uint64_t rejected_not_finite = 0;
  std::uint64_t skipped_stale = 0;
};

class PositionFilter {
 public:
  virtual ~PositionFilter() = default;

  // Filters the sample at `timestamp_us` (any monotonic clock, microseconds).
  FilterResult Filter(std::int64_t timestamp_us, const Eigen::Vector3d& position_mm);

  // Forgets the stream (hand loss): the next sample starts the filter afresh at its position.
  void Reset();

  const std::optional<Eigen::Vector3d>& output() const { return output_; }

  // True when the last accepted sample began a new segment the filter let through as a jump
  // (a relocation), so the stages after it should restart rather than smooth across it.
  virtual bool StartedNewSegment() const { return false; }
  const FilterCounters& counters() const { return counters_; }

 protected:
  // Filters a finite sample whose timestamp is after the previous one; `dt_s` is the time
  // since the previous sample in seconds, or 0 for the first sample after a reset.
  virtual Eigen::Vector3d Step(std::int64_t timestamp_us, double dt_s,
                               const Eigen::Vector3d& position_mm) = 0;
  // Drops the filter's own state.
  virtual void ResetState() = 0;

 private:
  std::optional<std::int64_t> last_timestamp_us_;
  std::optional<Eigen::Vector3d> output_;
  FilterCounters counters_;
};

}  // namespace handpick::hand
