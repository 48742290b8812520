#include "tests/soak/rss_series.h"

#include <algorithm>
#include <fstream>
#include <string>

namespace handpick::soak {

std::optional<std::int64_t> ReadVmRssKib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6));  // "VmRSS:  1234 kB"
  }
  return std::nullopt;
}

bool RssSeries::Sample(pid_t pid) {
  const auto kib = ReadVmRssKib(pid);
  if (!kib) return false;
  kib_.push_back(*kib);
  return true;
}

std::int64_t RssSeries::max_kib() const {
  return kib_.empty() ? 0 : *std::max_element(kib_.begin(), kib_.end());
}

double RssSeries::growth_percent() const {
  if (kib_.size() < 2 || kib_.front() <= 0) return 0;
  return 100.0 * static_cast<double>(kib_.back() - kib_.front()) /
         static_cast<double>(kib_.front());
}

}  // namespace handpick::soak
