#include "robot_server/core/feedback_monitor.h"

#include <cmath>
#include <cstdint>

namespace handpick::robot {
namespace {

constexpr std::int64_t kNotOverloaded = -1;
constexpr std::int64_t kNoReadYet = INT64_MIN;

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

// What a verdict from error bits reports: the temperature, the load, or the bits themselves.
double ErrorBitsValue(FaultCode code, const hardware::JointFeedback& joint) {
  if (code == FaultCode::kServoOverheat) return joint.temperature_c;
  if (code == FaultCode::kServoOverload) return joint.load;
  return static_cast<double>(joint.error_bits);
}

}  // namespace

std::string_view FaultCodeName(FaultCode code) {
  switch (code) {
    case FaultCode::kNone:
      return "none";
    case FaultCode::kBadTarget:
      return "bad target";
    case FaultCode::kUnreachableTarget:
      return "unreachable target";
    case FaultCode::kOperatorLost:
      return "operator lost";
    case FaultCode::kServoTimeout:
      return "servo timeout";
    case FaultCode::kServoCorrupt:
      return "servo corrupt replies";
    case FaultCode::kServoOverload:
      return "servo overload";
    case FaultCode::kServoOverheat:
      return "servo overheat";
    case FaultCode::kServoVoltage:
      return "servo input voltage";
    case FaultCode::kServoError:
      return "servo error";
    case FaultCode::kToolFault:
      return "tool fault";
    case FaultCode::kEmergencyStop:
      return "emergency stop";
    case FaultCode::kCommandRefused:
      return "command refused";
    case FaultCode::kPickAborted:
      return "pick aborted";
    case FaultCode::kSelfCheckFailed:
      return "self-check failed";
  }
  return "unknown";
}

FeedbackMonitor::FeedbackMonitor(const config::SafetyConfig& config)
    : max_temperature_c_(config.max_temperature_c()),
      max_load_(config.max_load()),
      overload_hold_us_(static_cast<std::int64_t>(config.overload_hold_ms() * 1000.0)),
      tolerate_corrupt_(config.tolerate_corrupt_replies()),
      max_gap_us_(static_cast<std::int64_t>(config.max_feedback_gap_ms() * 1000.0)),
      corrupt_report_us_(static_cast<std::int64_t>(config.corrupt_report_interval_ms() * 1000.0)) {
  Reset();
}

void FeedbackMonitor::Reset() {
  overload_since_us_.fill(kNotOverloaded);
  reported_.fill(FaultCode::kNone);
  last_good_us_.fill(kNoReadYet);
}

void FeedbackMonitor::NoteGoodRead(const hardware::JointFeedback& joint, int index,
                                   std::int64_t now_us) {
  last_good_us_[index] = now_us;
  corrupt_at_good_[index] = joint.corrupt_replies;
}

FeedbackVerdict FeedbackMonitor::JudgeFailedRead(const hardware::JointFeedback& joint, int index,
                                                 std::int64_t now_us) const {
  // Corruption is noise on the line: the last good reading stands until the gap is too long.
  const bool streak_has_corrupt = joint.corrupt_replies > corrupt_at_good_[index];
  if (tolerate_corrupt_ && streak_has_corrupt) {
    const std::int64_t gap_us = now_us - last_good_us_[index];
    if (gap_us < max_gap_us_) return {};
    return {FaultCode::kServoCorrupt, index, static_cast<double>(gap_us) / 1000.0};
  }
  if (joint.faulted) {
    return {FromBusStatus(joint.last_status), index,
            static_cast<double>(joint.consecutive_failures)};
  }
  return {};  // one missed read keeps the last state; the bus counts it
}

FeedbackVerdict FeedbackMonitor::Judge(const hardware::JointFeedback& joint, int index,
                                       std::int64_t now_us) {
  if (last_good_us_[index] == kNoReadYet) NoteGoodRead(joint, index, now_us);
  if (joint.stale || joint.faulted) return JudgeFailedRead(joint, index, now_us);
  NoteGoodRead(joint, index, now_us);
  if (const FaultCode bits = FromErrorBits(joint.error_bits); bits != FaultCode::kNone) {
    return {bits, index, ErrorBitsValue(bits, joint)};
  }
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

bool FeedbackMonitor::CorruptNotice(const hardware::JointFeedback& joint, int index,
                                    std::int64_t now_us, FeedbackVerdict* notice) {
  if (!tolerate_corrupt_ || joint.corrupt_replies <= corrupt_reported_[index] ||
      now_us < next_corrupt_report_us_[index]) {
    return false;
  }
  *notice = {FaultCode::kServoCorrupt, index,
             static_cast<double>(joint.corrupt_replies - corrupt_reported_[index]), false};
  corrupt_reported_[index] = joint.corrupt_replies;
  next_corrupt_report_us_[index] = now_us + corrupt_report_us_;
  return true;
}

int FeedbackMonitor::Check(const hardware::JointFeedbacks& feedback, std::int64_t now_us,
                           Verdicts* out) {
  int count = 0;
  for (int j = 0; j < static_cast<int>(hardware::kJointCount); ++j) {
    const FeedbackVerdict verdict = Judge(feedback[j], j, now_us);
    const bool is_new = verdict.code != reported_[j];
    reported_[j] = verdict.code;
    if (verdict.code != FaultCode::kNone && is_new) (*out)[count++] = verdict;
    if (CorruptNotice(feedback[j], j, now_us, &(*out)[count])) ++count;
  }
  return count;
}

}  // namespace handpick::robot
