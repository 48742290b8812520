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

  // Queues `command`; false when kCapacity commands are already waiting. An emergency stop is
  // never refused and never waits behind the others: it is sent first at the next Drain.
  bool Push(const QueuedCommand& command);
  // Moves every waiting command to `send` (called without the lock held): an emergency stop
  // first, then the others oldest first.
  template <class Send>
  std::size_t Drain(Send&& send) {
    std::array<QueuedCommand, kCapacity> batch;
    std::size_t count = 0;
    bool estop = false;
    {
      std::lock_guard lock(mutex_);
      estop = estop_pending_;
      estop_pending_ = false;
      for (; count < size_; ++count) batch[count] = ring_[(head_ + count) % kCapacity];
      head_ = (head_ + size_) % kCapacity;
      size_ = 0;
    }
    if (estop) send(QueuedCommand{handpick_CMD_EMERGENCY_STOP, 0});
    for (std::size_t i = 0; i < count; ++i) send(batch[i]);
    return count + (estop ? 1 : 0);
  }

 private:
  bool estop_pending_ = false;
  std::mutex mutex_;
  std::array<QueuedCommand, kCapacity> ring_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace handpick::station
