// The one interface every hand source implements (Leap device, recording replay, scripted
// operator): frames are pulled one at a time with a timeout, and the source's health can be
// read at any time from the same thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "shared/hand/hand_frame.h"

namespace handpick::sources {

// What one call to Next() produced.
enum class SourceStatus : std::uint8_t {
  kFrame,       // *out holds a new frame (with or without a hand)
  kNoFrame,     // no frame became due within the timeout; call again
  kEnd,         // the source is exhausted (end of a recording or script, no loop)
  kDeviceLost,  // the device or the tracking service went away; Next() keeps trying
  kError,       // the source cannot continue; Health().last_error says why
};

// The source's life cycle as the operator sees it.
enum class SourceState : std::uint8_t {
  kStarting,          // opened, no frame yet
  kStreaming,         // frames are flowing
  kWaitingForDevice,  // connected to the service, no device attached
  kDeviceLost,        // the device went away
  kServiceLost,       // the connection to the tracking service went away
  kEnded,             // end of a recording or script
  kFailed,            // unrecoverable error
};

// A snapshot of a source's health, for self-checks and status displays.
struct SourceHealth {
  SourceState state = SourceState::kStarting;
  bool connected = false;              // device / service / file available
  std::uint64_t frames_delivered = 0;  // Next() calls that returned kFrame
  std::uint64_t frames_skipped = 0;    // input frames dropped (malformed, out of order, ...)
  std::uint64_t errors = 0;            // errors seen (skips included)
  std::string last_error;              // the latest error, with where it happened
};

// A source of hand frames. Not thread-safe: call every method from one thread.
class HandSourceInterface {
 public:
  virtual ~HandSourceInterface() = default;

  // Waits at most `timeout` for the next frame and writes it to `out` when the status is
  // kFrame; `out` is left untouched otherwise. Does not allocate in the steady state of
  // the device and scripted sources.
  virtual SourceStatus Next(hand::HandFrame* out, std::chrono::microseconds timeout) = 0;

  // The current health snapshot.
  virtual SourceHealth Health() const = 0;

  // The current state alone, without copying the health's strings (read once per frame).
  virtual SourceState State() const { return Health().state; }

  // A one-line human description, e.g. "recording /data/wave.ndjson.gz (realtime, loop)".
  virtual std::string Describe() const = 0;

  // The robot is (no longer) picking. A live hand or a recording goes on regardless; a
  // closed-loop source (the scripted operator) waits. Call from the Next() thread.
  virtual void SetRobotBusy(bool /*busy*/) {}
  // The arm is (no longer) still moving toward the hand's target. A closed-loop source taps
  // only once it has arrived, as a person who watches the gripper does.
  virtual void SetArmMoving(bool /*moving*/) {}

  // How many fruits the source means to pick in one pass, for the session summary; 0 when it
  // cannot know (a live hand, a recording).
  virtual std::uint32_t FruitsToPick() const { return 0; }
};

// The status's name, e.g. "frame", "device lost".
constexpr std::string_view ToString(SourceStatus status) {
  switch (status) {
    case SourceStatus::kFrame:
      return "frame";
    case SourceStatus::kNoFrame:
      return "no frame";
    case SourceStatus::kEnd:
      return "end";
    case SourceStatus::kDeviceLost:
      return "device lost";
    case SourceStatus::kError:
      return "error";
  }
  return "unknown";
}

// The state's name, e.g. "streaming", "service lost".
constexpr std::string_view ToString(SourceState state) {
  switch (state) {
    case SourceState::kStarting:
      return "starting";
    case SourceState::kStreaming:
      return "streaming";
    case SourceState::kWaitingForDevice:
      return "waiting for device";
    case SourceState::kDeviceLost:
      return "device lost";
    case SourceState::kServiceLost:
      return "service lost";
    case SourceState::kEnded:
      return "ended";
    case SourceState::kFailed:
      return "failed";
  }
  return "unknown";
}

// Microseconds on the station's steady clock: the HandFrame::receive_time_us time base.
inline std::int64_t SteadyNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace handpick::sources
