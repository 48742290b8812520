#include "operator_station/station/console_command_inbox.h"

namespace handpick::station {

bool ConsoleCommandInbox::Push(const QueuedCommand& command) {
  std::lock_guard lock(mutex_);
  if (command.kind == handpick_CMD_EMERGENCY_STOP) {
    estop_pending_ = true;
    return true;
  }
  if (size_ == kCapacity) return false;
  ring_[(head_ + size_) % kCapacity] = command;
  ++size_;
  return true;
}

}  // namespace handpick::station
