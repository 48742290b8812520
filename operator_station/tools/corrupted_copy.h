// A copy of a recording with known bad input injected (not JSON, truncated lines, repeated
// frames), to show that the replay skips and counts each one instead of stopping.
#pragma once

#include <cstddef>
#include <filesystem>

namespace handpick::tools {

struct InjectedFaults {
  std::size_t not_json = 0;   // lines of plain text
  std::size_t truncated = 0;  // frame lines cut in half
  std::size_t repeated = 0;   // a frame line written twice (its timestamp does not advance)
  std::size_t total() const { return not_json + truncated + repeated; }
};

// Writes `source` (a .ndjson.gz or .ndjson recording) to `target` (plain .ndjson) with a fault
// after every `every`-th frame line, cycling through the three kinds. Throws
// std::runtime_error when either file cannot be opened.
InjectedFaults WriteCorruptedCopy(const std::filesystem::path& source,
                                  const std::filesystem::path& target, std::size_t every = 25);

}  // namespace handpick::tools
