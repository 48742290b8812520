// A crash-safe record of the pick in progress, so a robot server that was killed or lost
// power mid-pick knows it at the next start and reports it instead of carrying on blindly.
// One small text file per robot id in the state directory, replaced atomically (temp file,
// fsync, rename, fsync of the directory): a reader sees the old record or the new, never half.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "robot_server/core/harvest_sequencer.h"

namespace handpick::robot {

// What the journal remembers. phase kIdle: no pick in progress.
struct PickRecord {
  std::uint32_t pick_number = 0;
  HarvestPhase phase = HarvestPhase::kIdle;
  std::int64_t started_time_us = 0;  // wall clock, when the pick started
  std::int64_t phase_time_us = 0;    // wall clock, when `phase` began
  std::uint64_t session_id = 0;      // the station session the pick served (0: none known)

  bool in_progress() const { return phase != HarvestPhase::kIdle; }
  friend bool operator==(const PickRecord&, const PickRecord&) = default;
};

enum class JournalRead : std::uint8_t {
  kNone,        // no journal: first start, or the last run ended cleanly
  kRecord,      // a record was read
  kUnreadable,  // a file exists but does not parse: treat as a pick of unknown state
};

class PickJournal {
 public:
  // The journal of `robot_id` in `state_dir` (created when missing). Throws
  // std::runtime_error naming the directory when it cannot be created.
  PickJournal(const std::filesystem::path& state_dir, const std::string& robot_id);

  // Reads the record left by the last run.
  JournalRead Read(PickRecord* record) const;
  // Replaces the record atomically; false (with errno kept) when the file system refused.
  bool Write(const PickRecord& record) const;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
};

// "pick 3 phase cut started_us 1700000000000000 phase_us 1700000000100000", one line.
std::string FormatPickRecord(const PickRecord& record);
// Parses FormatPickRecord's line; false when it is not one.
bool ParsePickRecord(const std::string& line, PickRecord* record);

}  // namespace handpick::robot
