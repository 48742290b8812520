#include "robot_server/server/journal_writer.h"

#include <cerrno>
#include <cstring>

#include "shared/logging/logging.h"

namespace handpick::robot {

JournalWriter::JournalWriter(const PickJournal& journal)
    : journal_(journal), thread_([this] { Run(); }) {}

JournalWriter::~JournalWriter() {
  stop_.store(true);
  posted_.fetch_add(1);  // wakes the thread; a pending record is still written
  posted_.notify_one();
  thread_.join();
}

bool JournalWriter::TryPost(const PickRecord& record) {
  if (!slot_mutex_.try_lock()) return false;
  slot_ = record;
  slot_mutex_.unlock();
  pending_.store(true, std::memory_order_release);
  posted_.fetch_add(1, std::memory_order_release);
  posted_.notify_one();
  return true;
}

void JournalWriter::WritePending() {
  if (!pending_.exchange(false, std::memory_order_acq_rel)) return;
  const std::uint64_t posted = posted_.load(std::memory_order_acquire);
  PickRecord record;
  {
    std::lock_guard lock(slot_mutex_);
    record = slot_;
  }
  if (journal_.Write(record)) {
    written_.fetch_add(1, std::memory_order_relaxed);
  } else {
    const int error = errno;  // before anything else can overwrite it
    failures_.fetch_add(1, std::memory_order_relaxed);
    logging::Get("robot.journal")
        ->error(
            "cannot write the pick journal {}: {}; a crash now would not be reported, so "
            "fix the state directory (--state-dir)",
            journal_.path().string(), std::strerror(error));
  }
  settled_.store(SettledKey(record), std::memory_order_release);
  done_.store(posted, std::memory_order_release);
  done_.notify_all();
}

void JournalWriter::Run() {
  std::uint64_t seen = 0;
  while (true) {
    posted_.wait(seen, std::memory_order_acquire);
    seen = posted_.load(std::memory_order_acquire);
    // Only the newest record matters; a burst of phase changes costs one write.
    WritePending();
    if (stop_.load()) return;
  }
}

void JournalWriter::Flush() {
  const std::uint64_t target = posted_.load(std::memory_order_acquire);
  for (std::uint64_t done = done_.load(); done < target; done = done_.load()) {
    done_.wait(done);
  }
}

}  // namespace handpick::robot
