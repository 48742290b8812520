// Writes the pick journal on its own thread, so the control loop never waits for a disk:
// the loop posts the newest record without blocking, the thread makes it durable.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>

#include "robot_server/server/pick_journal.h"

namespace handpick::robot {

class JournalWriter {
 public:
  explicit JournalWriter(const PickJournal& journal);
  // Writes the last posted record (if still pending) before returning.
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // Hands `record` to the writer thread; never blocks. False when the thread holds the slot at
  // this instant: post again next cycle.
  bool TryPost(const PickRecord& record);
  // True once `record`'s pick and phase are written, or their write failed (logged): the
  // robot may act on that phase. Lock-free; for the control loop.
  bool Settled(const PickRecord& record) const {
    return settled_.load(std::memory_order_acquire) == SettledKey(record);
  }
  // Records made durable so far, and failed writes (the thread logs each).
  std::uint64_t written() const { return written_.load(std::memory_order_relaxed); }
  std::uint64_t failures() const { return failures_.load(std::memory_order_relaxed); }
  // Waits (off the hot path: tests, shutdown) until everything posted is written.
  void Flush();

 private:
  void Run();
  void WritePending();
  static std::uint64_t SettledKey(const PickRecord& record) {
    return (std::uint64_t{record.pick_number} << 8 | static_cast<std::uint64_t>(record.phase)) + 1;
  }

  const PickJournal& journal_;
  std::mutex slot_mutex_;  // the loop only try_locks it
  PickRecord slot_;
  std::atomic<bool> pending_{false};  // the slot holds a record not yet written
  std::atomic<std::uint64_t> posted_{0};
  std::atomic<std::uint64_t> done_{0};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> failures_{0};
  std::atomic<std::uint64_t> settled_{0};  // SettledKey of the last record written or failed
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace handpick::robot
