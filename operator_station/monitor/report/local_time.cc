#include "operator_station/monitor/report/local_time.h"

#include <ctime>

namespace handpick::report {

std::string LocalTimeText(std::int64_t wall_us, const char* format) {
  const auto seconds = static_cast<std::time_t>(wall_us / 1'000'000);
  std::tm local{};
  localtime_r(&seconds, &local);
  char text[64];
  const std::size_t length = std::strftime(text, sizeof text, format, &local);
  return std::string(text, length);
}

}  // namespace handpick::report
