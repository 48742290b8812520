// The monitor's guard against a faulty, other-version or hostile robot: every robot-side sample
// passes wire::CheckSample before a monitor shows, counts or logs it. Dropped samples are said
// in one log line at once, then at most one line every 5 s while they go on.
#pragma once

#include <cstdint>
#include <string>

#include "shared/dds/link_clock.h"
#include "shared/wire/sample_check.h"

namespace handpick::monitor {

class BelievedSamples {
 public:
  // `robot_id` is the monitor's robot filter; empty for every robot on the domain.
  explicit BelievedSamples(const std::string& robot_id);

  // False (and noted) for a sample that cannot be believed; types without a check (the
  // operator's) pass.
  template <class T>
  bool Believe(const T& sample) {
    if constexpr (requires { wire::CheckSample(sample); }) {
      return refused_.Admit(sample, dds::MonotonicMicros());
    }
    return true;
  }
  // Logs the samples dropped since the last line, when a line is due.
  void Report();
  std::uint64_t dropped() const { return refused_.count(); }

 private:
  std::string from_;
  wire::RefusedSamples refused_;
};

}  // namespace handpick::monitor
