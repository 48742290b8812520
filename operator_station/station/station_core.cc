#include "operator_station/station/station_core.h"

#include <algorithm>
#include <cstdio>

namespace handpick::station {

struct StartupStep {
  SessionPhase phase;
  double timeout_s;
  const char* what;  // what the station waits for, for the message when it gives up
  // A reader that matched the command writer after a write never gets that sample
  // (volatile), and over a lossy link discovery can take seconds: the same command (same
  // seq, which the robot applies once) goes again until the robot's status echoes it.
  bool resend_last_command;
};

namespace {

constexpr StartupStep kStartupSteps[] = {
    {SessionPhase::kWaitingForRobot, 30,
     "the robot (is robot_server running with the same --domain and --robot-id?)", false},
    {SessionPhase::kWaitingForReady, 30, "the arm to reach the picking-ready pose", true},
    {SessionPhase::kWaitingForTracking, 10, "tracking to be switched on", true},
};

const StartupStep& StepOf(SessionPhase phase) {
  for (const StartupStep& step : kStartupSteps) {
    if (step.phase == phase) return step;
  }
  return kStartupSteps[0];  // not reached: only start-up phases are looked up
}

}  // namespace

StationCore::StationCore(StationCoreOptions options, CommandSink& sink)
    : options_(std::move(options)),
      identity_{options_.robot_id, options_.station_id, options_.session_id,
                options_.operator_name},
      sink_(sink) {}

void StationCore::Start(std::int64_t now_us) {
  start_us_ = now_us;
  if (options_.auto_start) {
    EnterStartupStep(SessionPhase::kWaitingForRobot, now_us);
  } else {
    BeginSession(now_us);
  }
}

void StationCore::OnStatus(const handpick_RobotStatus& status) {
  robot_status_ = status;
  robot_seen_ = true;
}

void StationCore::OnJointState(const handpick_JointState& state, std::int64_t now_us) {
  joint_state_ = state;
  joint_state_seen_ = true;
  robot_clock_.AddExchange(state.echo_station_mono_us, state.echo_receive_mono_us, state.mono_us,
                           now_us);
  // One latency sample per target that reached the bus, measured by the robot across the two
  // clocks (a difference of one machine's wall clock and the other's would be off by their
  // offset).
  if (state.applied_target_seq == 0 || state.applied_target_seq == last_latency_seq_ ||
      state.applied_target_latency_us < 0) {
    return;
  }
  last_latency_seq_ = state.applied_target_seq;
  const double latency_ms = static_cast<double>(state.applied_target_latency_us) / 1000.0;
  latency_ms_.Add(latency_ms);
  recent_latency_ms_.Add(latency_ms);
  latency_uncertainty_us_ = state.latency_uncertainty_us;
}

bool StationCore::OnHarvestEvent(const handpick_HarvestEvent& event) {
  if (event.session_id != identity_.session_id) return false;
  if (event.outcome == handpick_OUTCOME_COMPLETED) {
    ++picks_completed_;
    pick_s_.Add(static_cast<double>(event.duration_us) / 1e6);
  } else if (event.outcome != handpick_OUTCOME_STARTED) {
    ++picks_aborted_;
  }
  return true;
}

bool StationCore::OnFault(const handpick_Fault& fault) {
  if (fault.session_id != identity_.session_id) return false;
  if (fault.severity >= handpick_SEVERITY_ERROR) ++faults_;
  return true;
}

SessionPhase StationCore::Tick(const StationTick& tick) {
  if (starting()) {
    StepStartup(tick);
  } else if (phase_ == SessionPhase::kRunning) {
    StepSession(tick);
  }
  return phase_;
}

std::uint64_t StationCore::SendCommand(handpick_CommandKind kind, double value) {
  last_command_ = MakeCommand(identity_, NextSeq(), kind, value);
  sink_.Write(last_command_);
  return last_command_.seq;
}

bool StationCore::starting() const {
  return phase_ == SessionPhase::kWaitingForRobot || phase_ == SessionPhase::kWaitingForReady ||
         phase_ == SessionPhase::kWaitingForTracking;
}

const char* StationCore::StartupWaitWhat() const {
  return startup_step_ != nullptr ? startup_step_->what : "";
}

double StationCore::StartupWaitTimeoutS() const { return step_wait_s_; }

std::string StationCore::WorkNotDone() const {
  if (!robot_seen_) return "robot '" + options_.robot_id + "' was never seen";
  if (picks_completed_ == 0) return "no fruit was picked";
  return {};
}

void StationCore::EnterStartupStep(SessionPhase phase, std::int64_t now_us) {
  phase_ = phase;
  startup_step_ = &StepOf(phase);
  step_deadline_us_ = now_us + static_cast<std::int64_t>(startup_step_->timeout_s * 1e6);
  // --duration bounds the whole run, the waits of the start-up included.
  if (options_.duration_s > 0) {
    const auto end_us = start_us_ + static_cast<std::int64_t>(options_.duration_s * 1e6);
    startup_cut_by_duration_ = end_us < step_deadline_us_;
    step_deadline_us_ = std::min(step_deadline_us_, end_us);
  }
  step_wait_s_ = static_cast<double>(step_deadline_us_ - now_us) / 1e6;
  next_resend_us_ = now_us + kStartCommandResendUs;
}

void StationCore::StepStartup(const StationTick& tick) {
  if (StartupStepReached(tick)) {
    FinishStartupStep(tick.now_us);
    return;
  }
  if (startup_step_->resend_last_command && !Applied(last_command_.seq) &&
      tick.now_us >= next_resend_us_) {
    sink_.Write(last_command_);
    next_resend_us_ = tick.now_us + kStartCommandResendUs;
  }
  if (tick.now_us >= step_deadline_us_) phase_ = SessionPhase::kGaveUp;
}

bool StationCore::StartupStepReached(const StationTick& tick) const {
  switch (phase_) {
    case SessionPhase::kWaitingForRobot:
      // Its status and joints arrived, and its command reader is matched.
      return robot_seen_ && joint_state_seen_ && tick.command_reader_matched;
    case SessionPhase::kWaitingForReady:
      // The robot applied this session's ready command and its arm stopped moving: status is
      // published on every change, so this cannot be an old sample.
      return robot_status_.mode == handpick_MODE_PICKING_READY && Applied(ready_command_seq_) &&
             !robot_status_.arm_moving;
    case SessionPhase::kWaitingForTracking:
      return robot_status_.tracking_on && Applied(last_command_.seq);
    default:
      return false;
  }
}

void StationCore::FinishStartupStep(std::int64_t now_us) {
  switch (phase_) {
    case SessionPhase::kWaitingForRobot:
      ready_command_seq_ = SendCommand(handpick_CMD_PICKING_READY_MODE, 0);
      EnterStartupStep(SessionPhase::kWaitingForReady, now_us);
      break;
    case SessionPhase::kWaitingForReady:
      SendCommand(handpick_CMD_TRACKING_ON, 0);
      EnterStartupStep(SessionPhase::kWaitingForTracking, now_us);
      break;
    default:
      BeginSession(now_us);
      break;
  }
}

void StationCore::BeginSession(std::int64_t now_us) {
  phase_ = SessionPhase::kRunning;
  tracking_since_us_ = now_us;  // the script's times count from here too
}

void StationCore::StepSession(const StationTick& tick) {
  const std::int64_t since_start_us = tick.now_us - tracking_since_us_;
  while (next_script_item_ < options_.script.size() &&
         since_start_us >= options_.script[next_script_item_].at_s * 1e6) {
    const TimedCommand& item = options_.script[next_script_item_++];
    SendCommand(item.kind, item.value);
  }
  robot_busy_ = robot_status_.mode == handpick_MODE_HARVESTING;
  if (!tick.source_ended || robot_busy_) {
    idle_since_us_.reset();
  } else if (!idle_since_us_) {
    idle_since_us_ = tick.now_us;
  }
  const bool out_of_time =
      options_.duration_s > 0 && tick.now_us - start_us_ >= options_.duration_s * 1e6;
  if ((options_.exit_when_done && WorkDone(tick)) || out_of_time) phase_ = SessionPhase::kDone;
}

bool StationCore::WorkDone(const StationTick& tick) const {
  return tick.source_ended && idle_since_us_ && tick.now_us - *idle_since_us_ >= kDoneQuietUs;
}

// Whether the robot's status says it applied this session's command `seq` (a seq of an earlier
// session, this station's before a restart, says nothing about this one's).
bool StationCore::Applied(std::uint64_t seq) const {
  return robot_status_.last_command_session_id == identity_.session_id &&
         robot_status_.last_command_seq >= seq;
}

std::string StationCore::LatencyMethod() const {
  if (latency_uncertainty_us_ < 0) return "not measured: no clock exchange with the robot yet";
  char text[96];
  std::snprintf(text, sizeof text, "one-way, offset-corrected ±%.2f ms",
                static_cast<double>(latency_uncertainty_us_) / 1000.0);
  return text;
}

SessionSummary StationCore::Summarize(const HandCounts& hand, std::int64_t now_us) const {
  SessionSummary s;
  s.frames = hand.frames;
  s.hand_frames = hand.hand_frames;
  s.harvest_gestures = hand.harvest_gestures;
  s.fruits_total = options_.fruits_to_pick != 0 ? options_.fruits_to_pick
                                                : static_cast<std::uint32_t>(hand.harvest_gestures);
  s.fruits_picked = picks_completed_;
  s.picks_aborted = picks_aborted_;
  s.mean_pick_s = pick_s_.Summarize().mean;
  s.duration_s = static_cast<double>(now_us - start_us_) / 1e6;
  const double tracked_s = static_cast<double>(now_us - tracking_since_us_) / 1e6;
  s.time_per_fruit_s = picks_completed_ > 0 ? tracked_s / picks_completed_ : 0;
  s.latency_ms = latency_ms_.Summarize();
  s.latency_method = LatencyMethod();
  const dds::LinkEstimate link = robot_clock_.Estimate(now_us);
  s.link_round_trip_ms = link.valid ? static_cast<double>(link.round_trip_us) / 1000.0 : -1;
  s.faults = faults_;
  s.robot_seen = robot_seen_;
  s.session_id = identity_.session_id;
  return s;
}

}  // namespace handpick::station
