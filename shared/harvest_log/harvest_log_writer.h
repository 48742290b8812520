// Writes harvest-log rows on its own thread, so the robot's loop never waits for the disk:
// Put() copies the row into a fixed ring (single producer, never blocks, never allocates) and
// the thread commits what has queued in one transaction. A full ring drops the row and counts
// it. A log that cannot be opened is logged once and rows are counted as dropped: logging
// never stops the robot. A damaged file is moved aside (kept, renamed) and a new one started.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "shared/harvest_log/harvest_log_builder.h"
#include "shared/harvest_log/harvest_log_db.h"

namespace handpick::harvest_log {

class HarvestLogWriter : public RowSink {
 public:
  static constexpr std::size_t kCapacity = 256;

  // `now_us` gives the wall clock for the retention (injected for tests).
  HarvestLogWriter(std::filesystem::path path, Retention retention,
                   std::function<std::int64_t()> now_us);
  // Commits everything queued before returning.
  ~HarvestLogWriter() override;
  HarvestLogWriter(const HarvestLogWriter&) = delete;
  HarvestLogWriter& operator=(const HarvestLogWriter&) = delete;

  // From one thread only (the robot's loop).
  void Put(const LogRow& row) override;
  // Waits (off the hot path: tests, shutdown) until every row put so far is committed or
  // dropped. A failed write is retried every second for a minute before its rows are dropped.
  void Flush();

  std::uint64_t written() const { return written_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  const std::filesystem::path& path() const { return path_; }

 private:
  void Run();
  bool Open();
  void CommitQueued();
  void DropPending(const std::string& why);

  std::filesystem::path path_;
  Retention retention_;
  std::function<std::int64_t()> now_us_;
  std::unique_ptr<HarvestLogDb> db_;  // the thread's only
  // Rows taken from the ring but not committed yet (a failed write is retried), the thread's.
  std::vector<LogRow> pending_;
  int failed_attempts_ = 0;
  static constexpr std::chrono::seconds kRetryEvery{1};
  static constexpr int kMaxAttempts = 60;           // then the rows are dropped and counted
  static constexpr std::size_t kMaxPending = 8192;  // rows; a day of picks is < 5000
  std::array<LogRow, kCapacity> ring_{};
  std::atomic<std::uint64_t> head_{0};     // rows put
  std::atomic<std::uint64_t> tail_{0};     // rows taken by the thread
  std::atomic<std::uint64_t> settled_{0};  // rows committed or dropped by the thread
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint32_t> wake_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace handpick::harvest_log
