#include "shared/harvest_log/harvest_log_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

#include "shared/wire/wire_enum_names.h"

namespace handpick::harvest_log {
static_assert(kArmJointCount == handpick_JOINT_COUNT &&
              kArmJointCount == static_cast<std::size_t>(kinematics::kJointCount));
namespace {

// A longer silence between two samples (a restart, a monitor that missed samples) adds no time.
constexpr std::int64_t kMaxStepUs = 1'000'000;
// A session without picks or faults still gets its row refreshed this often.
constexpr std::int64_t kSessionRefreshUs = 60'000'000;

template <std::size_t N>
void SetText(std::array<char, N>& out, std::string_view text) {
  out.fill('\0');
  std::memcpy(out.data(), text.data(), std::min(text.size(), N - 1));
}

double Ms(std::int64_t us) { return static_cast<double>(us) / 1e3; }

// The pick row's phase index of a harvest phase; -1 for idle or a value this build does not know.
int PhaseIndex(handpick_HarvestPhase phase) {
  const int index = static_cast<int>(phase) - static_cast<int>(handpick_PHASE_GRIP);
  return index >= 0 && index < static_cast<int>(kPhaseCount) ? index : -1;
}

}  // namespace

void HarvestLogBuilder::EnterSession(std::uint64_t session_id, std::int64_t time_us,
                                     const char* robot_id) {
  if (session_open_ && session_.session_id == session_id) return;
  if (session_open_) EmitSession();
  session_ = SessionRow{};
  SetText(session_.robot_id, robot_id);
  session_.session_id = session_id;
  session_.start_us = time_us;
  session_.end_us = time_us;
  rejected_at_session_start_ = targets_rejected_;
  late_at_session_start_ = targets_late_;
  session_open_ = true;
}

// Counts the time since the last sample into the session (tracking, link gap) and the pick
// (cutter).
void HarvestLogBuilder::AdvanceTo(std::int64_t time_us) {
  const std::int64_t step = time_us - now_us_;
  if (now_us_ != 0 && step > 0 && step <= kMaxStepUs) {
    if (session_open_ && tracking_ && !pick_open_)
      session_.tracking_s += static_cast<double>(step) / 1e6;
    if (pick_open_ && cutter_on_) pick_.cutter_on_ms += Ms(step);
  }
  if (time_us > now_us_) now_us_ = time_us;
  if (session_open_) {
    session_.end_us = std::max(session_.end_us, now_us_);
    if (link_down_) {
      session_.longest_link_gap_ms =
          std::max(session_.longest_link_gap_ms, Ms(now_us_ - link_down_since_us_));
    }
  }
}

void HarvestLogBuilder::Add(const handpick_RobotStatus& status) {
  AdvanceTo(status.time_us);
  tracking_ = status.tracking_on;
  targets_rejected_ = status.targets_rejected;
  targets_late_ = status.targets_late;
  const bool down =
      status.operator_link != handpick_LINK_OK && status.operator_link != handpick_LINK_NEVER;
  if (down && !link_down_) link_down_since_us_ = status.time_us;
  link_down_ = down;
  if (session_open_) {
    session_.targets_rejected =
        targets_rejected_ - std::min(targets_rejected_, rejected_at_session_start_);
    session_.targets_late = targets_late_ - std::min(targets_late_, late_at_session_start_);
  }
  if (pick_open_ && status.harvest_phase != phase_) {
    ClosePhase(status.time_us);
    phase_ = status.harvest_phase;
  }
}

void HarvestLogBuilder::Add(const handpick_JointState& joints) {
  AdvanceTo(joints.time_us);
  cutter_on_ = joints.cutter_on;
  goals_known_ = true;
  for (std::size_t i = 0; i < kArmJointCount; ++i) goals_rad_[i] = joints.joints[i].goal_rad;
  if (pick_open_) {
    for (std::size_t i = 0; i < kServoCount; ++i) {
      const handpick_ServoState& servo =
          i < handpick_JOINT_COUNT ? joints.joints[i] : joints.tools[i - handpick_JOINT_COUNT];
      if (std::isfinite(servo.load_fraction)) {
        pick_.peak_load[i] = std::max(pick_.peak_load[i], std::abs(servo.load_fraction));
      }
      if (std::isfinite(servo.temperature_c)) {
        pick_.peak_temperature_c[i] = std::max(pick_.peak_temperature_c[i], servo.temperature_c);
      }
    }
  }
  if (session_open_ && now_us_ - last_session_emit_us_ >= kSessionRefreshUs) EmitSession();
}

void HarvestLogBuilder::Add(const handpick_HarvestEvent& event) {
  AdvanceTo(event.time_us);
  EnterSession(event.session_id, event.time_us, event.robot_id);
  if (event.outcome == handpick_OUTCOME_STARTED) {
    OpenPick(event, event.time_us, handpick_PHASE_GRIP);
    return;
  }
  if (!pick_open_ || pick_.pick_number != event.pick_number) {
    // The end of a pick whose start the log did not see (a restart's interrupted pick).
    OpenPick(event, event.time_us - std::max<std::int64_t>(event.duration_us, 0),
             handpick_PHASE_IDLE);
  }
  ClosePick(event.time_us, event.outcome, event.reason);
}

// A pick still open has lost its end: it is logged as interrupted rather than dropped.
void HarvestLogBuilder::OpenPick(const handpick_HarvestEvent& event, std::int64_t start_us,
                                 handpick_HarvestPhase phase) {
  if (pick_open_) ClosePick(event.time_us, handpick_OUTCOME_INTERRUPTED, "its end never came");
  pick_ = PickRow{};
  SetText(pick_.robot_id, event.robot_id);
  pick_.session_id = event.session_id;
  SetText(pick_.station_id, event.station_id);
  SetText(pick_.operator_name, event.operator_name);
  pick_.pick_number = event.pick_number;
  pick_.start_us = start_us;
  if (phase == handpick_PHASE_GRIP) RecordTarget();
  pick_open_ = true;
  phase_ = phase;
  phase_since_us_ = start_us;
}

// The goals the arm holds when a pick starts are the last target's IK solution: the pick runs
// from there.
void HarvestLogBuilder::RecordTarget() {
  if (!goals_known_) return;
  pick_.joints_known = true;
  pick_.joint_goals_rad = goals_rad_;
  if (!arm_) return;
  const Eigen::Vector3d point =
      arm_->ForwardPosition(Eigen::Map<const kinematics::JointVector>(goals_rad_.data()));
  if (!point.allFinite()) return;
  pick_.target_known = true;
  pick_.target_m = {point.x(), point.y(), point.z()};
}

void HarvestLogBuilder::Add(const handpick_Fault& fault) {
  AdvanceTo(fault.time_us);
  EnterSession(fault.session_id, fault.time_us, fault.robot_id);
  FaultRow row;
  SetText(row.robot_id, fault.robot_id);
  row.session_id = fault.session_id;
  row.seq = fault.seq;
  row.time_us = fault.time_us;
  SetText(row.code, wire::FaultCodeName(fault.code));
  SetText(row.severity, wire::FaultSeverityName(fault.severity));
  row.active = fault.active;
  row.joint = fault.joint_index;
  row.pick_number = pick_open_ ? pick_.pick_number : 0;
  SetText(row.text, fault.text);
  sink_.Put(row);
  if (fault.active) {
    ++session_.faults;
    if (pick_open_) ++pick_.faults;
  }
  EmitSession();
}

void HarvestLogBuilder::FlushSession() {
  if (session_open_) EmitSession();
}

void HarvestLogBuilder::ClosePhase(std::int64_t time_us) {
  const int index = PhaseIndex(phase_);
  if (index >= 0 && time_us > phase_since_us_) {
    pick_.phase_ms[static_cast<std::size_t>(index)] += Ms(time_us - phase_since_us_);
  }
  phase_since_us_ = time_us;
}

void HarvestLogBuilder::ClosePick(std::int64_t end_us, handpick_HarvestOutcome outcome,
                                  const char* reason) {
  ClosePhase(end_us);
  pick_.end_us = end_us;
  SetText(pick_.outcome, wire::HarvestOutcomeName(outcome));
  SetText(pick_.reason, outcome == handpick_OUTCOME_COMPLETED ? "" : reason);
  sink_.Put(pick_);
  pick_open_ = false;
  phase_ = handpick_PHASE_IDLE;
  if (outcome == handpick_OUTCOME_COMPLETED) {
    ++session_.picks;
  } else {
    ++session_.aborted;
  }
  session_.picking_s += static_cast<double>(end_us - pick_.start_us) / 1e6;
  EmitSession();
}

void HarvestLogBuilder::EmitSession() {
  sink_.Put(session_);
  last_session_emit_us_ = now_us_;
}

}  // namespace handpick::harvest_log
