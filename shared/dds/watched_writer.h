// A writer of a target or telemetry stream that monitoring tools also watch. The peer's copy
// (the station's targets for the robot, the robot's joint states for the station) is written
// at once in the default partition; the watchers' copy goes into kWatcherPartition from a
// thread of its own.
//
// Why: with unicast (Wi-Fi) every matched reader costs the writing thread one send. With 20
// monitors reading the peer's stream, a joint state took the robot's control thread 20 sends,
// and a target that arrived meanwhile waited for them (the end-to-end p99 rose x1.3 on top of
// the real-time class). Now the control thread hands the watchers' copy to a bounded queue
// and goes on; the relay thread, in the ordinary scheduling class, sends it to however many
// watchers there are.
//
// Queueing the watchers' copy never blocks, allocates or throws. Call Write() from one thread
// (the queue has a single producer: the station's hand thread, the robot's control loop).
// When the relay thread falls a whole queue behind (kQueueDepth samples) the watchers' copy of
// the newest sample is dropped and counted; the peer's copy never is. A watcher over a slow
// link never stalls the control thread either: if a send blocks, it blocks the relay thread.
#pragma once

#include <pthread.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <type_traits>

#include "shared/dds/writer.h"
#include "shared/logging/logging.h"

namespace handpick::dds {

template <WireType T>
class WatchedWriter {
 public:
  // Samples queued for the watchers: about half a second of a 120 Hz stream.
  static constexpr std::uint64_t kQueueDepth = 64;
  // Run first on the relay thread, e.g. app::ServeWatchersLast: watchers never outrank the
  // control path.
  using ThreadStart = void (*)();

  explicit WatchedWriter(const Participant& participant, ThreadStart on_relay_start = nullptr)
      : peer_(participant),
        watchers_(participant, {.qos = WatcherQos(TopicTraits<T>::kRole)}),
        queue_(std::make_unique<T[]>(kQueueDepth)),
        relay_([this, on_relay_start] { Relay(on_relay_start); }) {}
  ~WatchedWriter() {
    stop_.store(true, std::memory_order_release);
    Wake();
    relay_.join();
  }
  WatchedWriter(const WatchedWriter&) = delete;
  WatchedWriter& operator=(const WatchedWriter&) = delete;

  // The peer's copy now; the watchers' copy queued for the relay thread.
  Status Write(const T& sample) {
    const Status written = peer_.Write(sample);
    QueueForWatchers(sample);
    return written;
  }

  // Watchers' copies dropped because the relay thread was a whole queue behind.
  std::uint64_t watcher_copies_dropped() const { return dropped_.load(std::memory_order_relaxed); }
  // Watchers' copies Cyclone refused to write.
  std::uint64_t watcher_copies_failed() const { return failed_.load(std::memory_order_relaxed); }

  // At the end of a run: warns on `component`'s logger when watchers missed copies.
  void LogWatcherLosses(const char* component) const {
    const std::uint64_t dropped = watcher_copies_dropped();
    const std::uint64_t failed = watcher_copies_failed();
    if (dropped == 0 && failed == 0) return;
    logging::Get(component)->warn(
        "{}: watchers missed {} copies (relay thread behind) and {} more (write failed); the "
        "peer's copies were not affected",
        TopicTraits<T>::kName, dropped, failed);
  }

  const Writer<T>& peer() const { return peer_; }
  const Writer<T>& watchers() const { return watchers_; }

 private:
  static_assert(std::is_trivially_copyable_v<T>, "queued by copy: fixed-size members only");

  void QueueForWatchers(const T& sample) {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == kQueueDepth) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    queue_[head % kQueueDepth] = sample;
    head_.store(head + 1, std::memory_order_release);
    Wake();
  }

  void Wake() {
    wake_.fetch_add(1, std::memory_order_release);
    wake_.notify_one();  // a futex wake only while the relay thread waits; never blocks
  }

  void Relay(ThreadStart on_start) {
    pthread_setname_np(pthread_self(), "watcher-copy");
    if (on_start != nullptr) on_start();
    for (;;) {
      const std::uint32_t seen = wake_.load(std::memory_order_acquire);
      SendQueued();
      if (stop_.load(std::memory_order_acquire)) return;
      wake_.wait(seen, std::memory_order_acquire);
    }
  }

  void SendQueued() {
    std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    for (; tail != head; ++tail) {
      if (!watchers_.Write(queue_[tail % kQueueDepth]).ok()) {
        failed_.fetch_add(1, std::memory_order_relaxed);
      }
      tail_.store(tail + 1, std::memory_order_release);
    }
  }

  Writer<T> peer_;
  Writer<T> watchers_;
  std::unique_ptr<T[]> queue_;          // kQueueDepth slots, allocated once
  std::atomic<std::uint64_t> head_{0};  // next slot the writing thread fills
  std::atomic<std::uint64_t> tail_{0};  // next slot the relay thread sends
  std::atomic<std::uint32_t> wake_{0};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> failed_{0};
  std::thread relay_;  // last: starts once everything above exists
};

}  // namespace handpick::dds
