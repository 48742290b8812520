#include "robot_server/core/feedback_monitor.h"

#include <cmath>

namespace handpick::robot {
namespace {

constexpr std::int64_t kNotOverloaded = -1;

FaultCode FromErrorBits(std::uint8_t bits) {
  if (bits & hardware::kErrorOverheating) return FaultCode::kServoOverheat;
  if (bits & hardware::kErrorOverload) return FaultCode::kServoOverload;
  if (bits & hardware::kErrorInputVoltage) return FaultCode::kServoVoltage;
  if (bits != 0) return FaultCode::kServoError;
  return FaultCode::kNone;
}

FaultCode FromBusStatus(hardware::BusStatus status) {
  return status == hardware::BusStatus::kCorrupt ? FaultCode::kServoCorrupt
                                                 : FaultCode::kServoTimeout;
}

}  // namespace

std::string_view FaultCodeName(FaultCode code) {
  switch (code) {
    case FaultCode::kNone: return "none";
    case FaultCode::kBadTarget: return "bad target";
    case FaultCode::kUnreachableTarget: return "unreachable target";
    case FaultCode::kOperatorLost: return "operator lost";
    case FaultCode::kServoTimeout: return "servo timeout";
    case FaultCode::kServoCorrupt: return "servo corrupt replies";
    case FaultCode::kServoOverload: return "servo overload";
    case FaultCode::kServoOverheat: return "servo overheat";
    case FaultCode::kServoVoltage: return "servo input voltage";
    case FaultCode::kServoError: return "servo error";
    case FaultCode::kToolFault: return "tool fault";
    case FaultCode::kEmergencyStop: return "emergency stop";
    case FaultCode::kCommandRefused: return "command refused";
    case FaultCode::kPickAborted: return "pick aborted";
  }
  return "unknown";
}

FeedbackMonitor::FeedbackMonitor(const config::SafetyConfig& config)
    : max_temperature_c_(config.max_temperature_c()),
      max_load_(config.max_load()),
      overload_hold_us_(static_cast<std::int64_t>(config.overload_hold_ms() * 1000.0)) {
  Reset();
}

void FeedbackMonitor::Reset() {
  overload_since_us_.fill(kNotOverloaded);
  reported_.fill(FaultCode::kNone);
}

FeedbackVerdict FeedbackMonitor::Judge(const hardware::JointFeedback& joint, int index,
                                       std::int64_t now_us) {
  if (joint.faulted) return {FromBusStatus(joint.last_status), index, 0};
  if (const FaultCode bits = FromErrorBits(joint.error_bits); bits != FaultCode::kNone) {
    return {bits, index, static_cast<double>(joint.error_bits)};
  }
  if (joint.stale) return {};  // one missed read keeps the last state; the bus counts it
  if (joint.temperature_c > max_temperature_c_) {
    return {FaultCode::kServoOverheat, index, joint.temperature_c};
  }
  if (std::abs(joint.load) <= max_load_) {
    overload_since_us_[index] = kNotOverloaded;
    return {};
  }
  if (overload_since_us_[index] == kNotOverloaded) overload_since_us_[index] = now_us;
  if (now_us - overload_since_us_[index] >= overload_hold_us_) {
    return {FaultCode::kServoOverload, index, joint.load};
  }
  return {};
}

int FeedbackMonitor::Check(const hardware::JointFeedbacks& feedback, std::int64_t now_us,
                           Verdicts* out) {
  int count = 0;
  for (int j = 0; j < static_cast<int>(hardware::kJointCount); ++j) {
    const FeedbackVerdict verdict = Judge(feedback[j], j, now_us);
    const bool is_new = verdict.code != reported_[j];
    reported_[j] = verdict.code;
    if (verdict.code != FaultCode::kNone && is_new) (*out)[count++] = verdict;
  }
  return count;
}

}  // namespace handpick::robot
