#include "shared/harvest_log/harvest_log_writer.h"

#include <chrono>
#include <string>
#include <vector>

#include "shared/app/thread_priority.h"
#include "shared/logging/logging.h"

namespace handpick::harvest_log {
namespace {

constexpr std::int64_t kRetentionEveryUs = 3'600'000'000;  // hourly

// Where a damaged log goes: next to it, with the time it was found.
std::filesystem::path AsidePath(const std::filesystem::path& path, std::int64_t now_us) {
  return path.string() + ".damaged-" + std::to_string(now_us / 1'000'000);
}

}  // namespace

HarvestLogWriter::HarvestLogWriter(std::filesystem::path path, Retention retention,
                                   std::function<std::int64_t()> now_us)
    : path_(std::move(path)), retention_(retention), now_us_(std::move(now_us)), thread_([this] {
        app::LeaveRealtimeClass();  // SQLite commits are not on the control path
        Run();
      }) {}

HarvestLogWriter::~HarvestLogWriter() {
  stop_.store(true, std::memory_order_release);
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_one();
  thread_.join();
}

void HarvestLogWriter::Put(const LogRow& row) {
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) >= kCapacity) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  ring_[head % kCapacity] = row;
  head_.store(head + 1, std::memory_order_release);
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_one();
}

void HarvestLogWriter::Flush() {
  const std::uint64_t target = head_.load(std::memory_order_acquire);
  while (settled_.load(std::memory_order_acquire) < target) {
    wake_.fetch_add(1, std::memory_order_release);
    wake_.notify_one();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool HarvestLogWriter::Open() {
  auto log = logging::Get("harvest_log");
  try {
    db_ = std::make_unique<HarvestLogDb>(path_);
  } catch (const HarvestLogError& e) {
    if (e.kind() != HarvestLogError::Kind::kDamaged) {
      log->error("{}; picks are not logged", e.what());
      return false;
    }
    const auto aside = AsidePath(path_, now_us_());
    std::error_code error;
    std::filesystem::rename(path_, aside, error);
    std::filesystem::remove(path_.string() + "-wal", error);
    std::filesystem::remove(path_.string() + "-shm", error);
    log->error("{}; moved to {}, starting a new log", e.what(), aside.string());
    try {
      db_ = std::make_unique<HarvestLogDb>(path_);
    } catch (const HarvestLogError& again) {
      log->error("{}; picks are not logged", again.what());
      return false;
    }
  }
  log->info("harvest log {}", path_.string());
  return true;
}

void HarvestLogWriter::CommitQueued() {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  const std::uint64_t head = head_.load(std::memory_order_acquire);
  for (std::uint64_t i = tail; i < head; ++i) pending_.push_back(ring_[i % kCapacity]);
  tail_.store(head, std::memory_order_release);
  if (pending_.empty()) return;
  if (db_ == nullptr) {
    DropPending("the log is not open");
  } else {
    try {
      db_->Write(pending_);
      written_.fetch_add(pending_.size(), std::memory_order_relaxed);
      if (failed_attempts_ > 0) {
        logging::Get("harvest_log")
            ->info("harvest log written again after {} failed attempts; nothing lost",
                   failed_attempts_);
      }
      failed_attempts_ = 0;
      pending_.clear();
    } catch (const HarvestLogError& e) {
      // Kept for the next attempt: a lock held past the busy timeout or a full disk is
      // usually over within seconds, and a pick row is the grower's record.
      if (++failed_attempts_ == 1) {
        logging::Get("harvest_log")
            ->error("{}; {} rows kept, retrying every {} s", e.what(), pending_.size(),
                    kRetryEvery.count());
      }
      if (failed_attempts_ >= kMaxAttempts || pending_.size() > kMaxPending) DropPending(e.what());
    }
  }
  if (pending_.empty()) settled_.store(head, std::memory_order_release);
}

void HarvestLogWriter::DropPending(const std::string& why) {
  dropped_.fetch_add(pending_.size(), std::memory_order_relaxed);
  logging::Get("harvest_log")
      ->error("{} ({} rows lost after {} attempts)", why, pending_.size(), failed_attempts_);
  pending_.clear();
  failed_attempts_ = 0;
}

void HarvestLogWriter::Run() {
  const bool opened = Open();
  std::int64_t next_retention_us = 0;
  while (true) {
    const std::uint32_t seen = wake_.load(std::memory_order_acquire);
    CommitQueued();
    if (opened && now_us_() >= next_retention_us) {
      try {
        const auto deleted = db_->ApplyRetention(retention_, now_us_());
        if (deleted > 0) {
          logging::Get("harvest_log")->info("retention: {} old rows deleted", deleted);
        }
      } catch (const HarvestLogError& e) {
        logging::Get("harvest_log")->error("{}", e.what());
      }
      next_retention_us = now_us_() + kRetentionEveryUs;
    }
    if (stop_.load(std::memory_order_acquire)) {
      CommitQueued();
      if (!pending_.empty()) DropPending("stopping with the log still failing");
      settled_.store(head_.load(std::memory_order_acquire), std::memory_order_release);
      return;
    }
    if (!pending_.empty()) {
      std::this_thread::sleep_for(kRetryEvery);  // rows to retry: do not wait for the next
      continue;
    }
    wake_.wait(seen, std::memory_order_acquire);
  }
}

}  // namespace handpick::harvest_log
