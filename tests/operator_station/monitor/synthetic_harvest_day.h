// A made-up but plausible day of harvesting written straight into a harvest log: per robot,
// sessions of about an hour with a break between, picks spaced by the operator's targeting time,
// most completed and some failed for a handful of reasons, targets spread over the workspace,
// servos warming up over the day and a few faults. For the report's tests and benchmark.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace handpick::testing {

struct SyntheticDay {
  std::vector<std::string> robots = {"arm1", "arm2"};
  double hours = 10;
  std::int64_t start_us = 1'797'573'600'000'000;  // 2026-12-18 06:00 UTC
  std::uint32_t seed = 7;
};

struct SyntheticDayCounts {
  std::size_t picks = 0;
  std::size_t sessions = 0;
  std::size_t faults = 0;
};

// Writes the day into the log at `path` (created); returns what it wrote.
SyntheticDayCounts WriteSyntheticDay(const std::filesystem::path& path, const SyntheticDay& day);

}  // namespace handpick::testing
