// Commands from the browser console on their way to the station's command path: the web
// server's thread pushes, the station's main thread drains and sends them like its own keys.
// Bounded and allocation-free after construction; never touched by the hand thread.
#pragma once

#include <array>
#include <cstddef>
#include <mutex>

#include "handpick_operator.h"

namespace handpick::station {

struct QueuedCommand {
  handpick_CommandKind kind = handpick_CMD_ZERO_MODE;
  double value = 0;  // speed fraction, or harvest gesture (0 double tap, 1 pinch)
};

class ConsoleCommandInbox {
 public:
  static constexpr std::size_t kCapacity = 32;

  // Queues `command`; false when kCapacity commands are already waiting.
  bool Push(const QueuedCommand& command);
  // Moves every waiting command, oldest first, to `send` (called without the lock held).
  template <class Send>
  std::size_t Drain(Send&& send) {
    std::array<QueuedCommand, kCapacity> batch;
    std::size_t count = 0;
    {
      std::lock_guard lock(mutex_);
      for (; count < size_; ++count) batch[count] = ring_[(head_ + count) % kCapacity];
      head_ = (head_ + size_) % kCapacity;
      size_ = 0;
    }
    for (std::size_t i = 0; i < count; ++i) send(batch[i]);
    return count;
  }

 private:
  std::mutex mutex_;
  std::array<QueuedCommand, kCapacity> ring_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace handpick::station
