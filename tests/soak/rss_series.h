// Resident memory of a process over a soak run, read from /proc/PID/status (VmRSS).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace handpick::soak {

// VmRSS of `pid` in KiB, or nullopt when the process is gone or the line is missing.
std::optional<std::int64_t> ReadVmRssKib(pid_t pid);

class RssSeries {
 public:
  // Appends one reading of `pid`; false when it could not be read (process gone).
  bool Sample(pid_t pid);
  void Add(std::int64_t kib) { kib_.push_back(kib); }

  std::size_t size() const { return kib_.size(); }
  std::int64_t first_kib() const { return kib_.empty() ? 0 : kib_.front(); }
  std::int64_t last_kib() const { return kib_.empty() ? 0 : kib_.back(); }
  std::int64_t max_kib() const;
  // (last - first) / first in percent; 0 with fewer than two readings.
  double growth_percent() const;

 private:
  std::vector<std::int64_t> kib_;
};

}  // namespace handpick::soak
