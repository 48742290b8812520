// `handpick-monitor log`: keeps a harvest log from the DDS events (`log --db FILE`), the same
// file format the robot server writes in its state folder, so a laptop away from the robot has
// it too; and reads one (`log picks|sessions|faults --db FILE [--since 1h] [--json]`).
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "shared/dds/dds_flags.h"
#include "shared/dds/participant.h"

namespace handpick::monitor {

struct HarvestLogFlags {
  std::string db;
  std::string robot_config;  // the robot's config, for its arm's geometry (pick targets)
  std::string since;  // "90m", "2h", "1d" (before now) or "2026-12-18T06:00" (local time)
  std::string until;
  bool json = false;
};

struct HarvestLogCommands {
  CLI::App* log = nullptr;
  CLI::App* picks = nullptr;
  CLI::App* sessions = nullptr;
  CLI::App* faults = nullptr;
  bool parsed() const { return log != nullptr && log->parsed(); }
};

// The `log` command and its readers; the caller adds the DDS flags to `log`.
HarvestLogCommands AddHarvestLogCommands(CLI::App& app, HarvestLogFlags& flags);

// Runs `log` (keeping the log from DDS until `stop_requested`) or one of its readers. Returns
// the exit code; errors (a missing, damaged or newer log, a bad --since) go to stderr.
int RunHarvestLogCommand(const HarvestLogCommands& commands, const HarvestLogFlags& flags,
                         const dds::DdsFlags& dds_flags, const std::string& robot_filter,
                         const std::function<bool()>& stop_requested, std::ostream& out);

// "90m" / "2h" / "1d" / "45s" before `now_us`, or a local time "YYYY-MM-DDTHH:MM[:SS]"; µs since
// the epoch, or std::nullopt with `error` set.
std::optional<std::int64_t> ParseLogTime(const std::string& text, std::int64_t now_us,
                                         std::string* error);

}  // namespace handpick::monitor
