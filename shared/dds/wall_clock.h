// Wall-clock microseconds since the Unix epoch, the unit of every *_time_us field on the wire.
#pragma once

#include <chrono>
#include <cstdint>

namespace handpick::dds {

inline std::int64_t WallClockMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace handpick::dds
