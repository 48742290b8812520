// Wall-clock instants as this machine's local time, for the people who read the harvest log,
// its report and plots.
#pragma once

#include <cstdint>
#include <string>

namespace handpick::report {

// `wall_us` (µs since the Unix epoch) in local time, formatted by strftime's `format` (e.g.
// "%Y-%m-%d %H:%M:%S"); at most 63 characters.
std::string LocalTimeText(std::int64_t wall_us, const char* format);

}  // namespace handpick::report
