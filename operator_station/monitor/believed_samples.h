// The monitor's guard against a faulty, other-version or hostile robot: every robot-side sample
// passes wire::CheckSample before a monitor shows, counts or logs it. Dropped samples are said
// in one log line at once, then at most one line every 5 s while they go on.
#pragma once

#include <cstdint>
#include <string>

#include "shared/dds/link_clock.h"
#include "shared/dds/reader.h"
#include "shared/dds/status.h"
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
  // Takes everything `reader` holds, in batches until it is empty, and passes each believable
  // sample to `add`; the first DDS error ends it and is returned.
  template <class T, class Add>
  dds::Status TakeBelieved(dds::Reader<T>& reader, Add&& add) {
    while (true) {
      const auto taken = reader.Take();
      if (!taken.ok()) return taken.status();
      for (const T& sample : taken->samples) {
        if (Believe(sample)) add(sample);
      }
      if (taken->samples.empty() && taken->not_alive_notices == 0) return {};
    }
  }
  // Logs the samples dropped since the last line, when a line is due.
  void Report();
  std::uint64_t dropped() const { return refused_.count(); }

 private:
  std::string from_;
  wire::RefusedSamples refused_;
};

}  // namespace handpick::monitor
