// Events the robot controller raises for publication (faults, pick outcomes), queued in a
// fixed-capacity ring so raising one in the control loop never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string_view>

namespace handpick::robot {

enum class FaultCode : std::uint8_t {
  kNone,
  kBadTarget,          // a target failed intake validation
  kUnreachableTarget,  // a valid target has no admissible IK solution
  kOperatorLost,       // the operator's stream went silent past its deadline
  kServoTimeout,       // a servo stopped answering
  kServoCorrupt,       // corrupted replies from a servo
  kServoOverload,      // overload error bit or sustained load above the limit
  kServoOverheat,      // overheat error bit or temperature above the limit
  kServoVoltage,       // input voltage error bit
  kServoError,         // any other servo error bit
  kToolFault,          // gripper, twist or cutter driver failure
  kEmergencyStop,      // the operator pressed e-stop
  kCommandRefused,     // a command that is not allowed now
  kPickAborted,        // a pick ended before completion
  kSelfCheckFailed,    // a joint failed the active self-check
};
std::string_view FaultCodeName(FaultCode code);

enum class FaultSeverity : std::uint8_t { kInfo, kWarning, kError, kCritical };

enum class EventKind : std::uint8_t { kFault, kPickStarted, kPickCompleted, kPickAborted };

struct ControllerEvent {
  EventKind kind = EventKind::kFault;
  FaultCode code = FaultCode::kNone;
  FaultSeverity severity = FaultSeverity::kInfo;
  std::int8_t joint = -1;         // joint index, -1 when not about one joint
  std::uint32_t pick_number = 0;  // for pick events
  double duration_s = 0;          // for pick completion/abort
  std::int64_t time_us = 0;
  std::array<char, 128> text{};   // NUL-terminated human text

  std::string_view message() const { return text.data(); }
};

// Fixed-capacity FIFO; when full, the oldest event is dropped and counted.
class EventQueue {
 public:
  static constexpr std::size_t kCapacity = 64;

  // Appends an event with printf-style text (truncated to fit).
  template <typename... Args>
  void Push(ControllerEvent event, const char* format, Args... args) {
    if constexpr (sizeof...(Args) == 0) {
      std::snprintf(event.text.data(), event.text.size(), "%s", format);  // plain text
    } else {
      std::snprintf(event.text.data(), event.text.size(), format, args...);
    }
    if (size_ == kCapacity) {
      head_ = (head_ + 1) % kCapacity;
      --size_;
      ++dropped_;
    }
    events_[(head_ + size_) % kCapacity] = event;
    ++size_;
  }
  // Takes the oldest event; false when empty.
  bool Pop(ControllerEvent* out) {
    if (size_ == 0) return false;
    *out = events_[head_];
    head_ = (head_ + 1) % kCapacity;
    --size_;
    return true;
  }
  std::size_t size() const { return size_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  std::array<ControllerEvent, kCapacity> events_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace handpick::robot
