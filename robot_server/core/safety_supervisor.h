// Decides, from the operator stream's timing, e-stop and servo faults, whether the arm may
// follow targets, must hold, or must go to its safe state. Pure: time is passed in.
#pragma once

#include <cstdint>
#include <string_view>

#include "handpick/config/robot.pb.h"

namespace handpick::robot {

enum class LinkState : std::uint8_t {
  kNever,     // no operator sample seen yet
  kOk,        // samples arrive within the deadline
  kLost,      // silent past the deadline: hold
  kTimedOut,  // silent past safe_state_after: go to the safe state
};

std::string_view LinkStateName(LinkState state);

struct SafetyDecision {
  LinkState link = LinkState::kNever;
  bool estop_latched = false;
  bool fault_latched = false;     // a servo fault stopped the arm; needs a fault reset
  bool rearm_required = false;    // the link was lost; the operator must re-arm
  bool tracking_allowed = false;  // the arm may follow operator targets now
};

class SafetySupervisor {
 public:
  explicit SafetySupervisor(const config::SafetyConfig& config);

  // Any sample from the operator (with or without a hand) proves the link alive.
  void OnOperatorSample(std::int64_t now_us);
  void OnEmergencyStop() { estop_latched_ = true; }
  void OnServoFault() { fault_latched_ = true; }
  // Clears the e-stop and fault latches. Returns false while the link is not ok.
  bool OnFaultReset(std::int64_t now_us);
  // The operator confirms tracking may resume after a link loss. False while the link is down.
  bool OnReArm(std::int64_t now_us);

  // The decision at `now_us`; also records a link loss so re-arm becomes required.
  SafetyDecision Evaluate(std::int64_t now_us);

 private:
  LinkState LinkAt(std::int64_t now_us) const;

  std::int64_t deadline_us_;
  std::int64_t safe_after_us_;
  bool seen_operator_ = false;
  std::int64_t last_sample_us_ = 0;
  bool estop_latched_ = false;
  bool fault_latched_ = false;
  bool rearm_required_ = false;
};

}  // namespace handpick::robot
