#include "robot_server/server/robot_node.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "robot_server/hardware/joint_bus_factory.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_factory.h"
#include "robot_server/server/startup_position.h"
#include "robot_server/server/wire_conversion.h"
#include "shared/app/program.h"
#include "shared/app/thread_priority.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "shared/logging/logging.h"

namespace handpick::robot {
namespace {

enum WakeToken : dds::WaitToken { kWakeTargets = 1, kWakeCommands = 2, kWakeGestures = 3 };

// A noisy line (corrupted replies) can spoil one bring-up; each attempt starts from configure.
constexpr int kBringUpAttempts = 20;
constexpr std::chrono::milliseconds kBringUpPause{50};

std::int64_t PeriodUs(double rate_hz) { return static_cast<std::int64_t>(1e6 / rate_hz); }

hardware::ToolClock::time_point ToolTime(std::int64_t now_us) {
  return hardware::ToolClock::time_point(std::chrono::microseconds(now_us));
}

// What a change of makes the status worth publishing at once.
bool StatusChanged(const handpick_RobotStatus& a, const handpick_RobotStatus& b) {
  return a.mode != b.mode || a.harvest_phase != b.harvest_phase ||
         a.operator_link != b.operator_link || a.tracking_on != b.tracking_on ||
         a.estop_latched != b.estop_latched || a.fault_latched != b.fault_latched ||
         a.arm_moving != b.arm_moving || a.rearm_required != b.rearm_required ||
         a.fruit_count != b.fruit_count || a.picks_aborted != b.picks_aborted ||
         a.speed_fraction != b.speed_fraction || a.harvest_gesture != b.harvest_gesture ||
         a.last_command_seq != b.last_command_seq ||
         a.last_command_session_id != b.last_command_session_id;
}

}  // namespace

RobotNode::RobotNode(const RobotNodeOptions& options)
    : options_(options),
      participant_(dds::MakeParticipant(options.dds)),
      targets_(participant_, {.robot_id = options.config.robot_id()}),
      commands_(participant_, {.robot_id = options.config.robot_id()}),
      gestures_(participant_, {.robot_id = options.config.robot_id()}),
      joint_state_writer_(participant_, app::ServeWatchersLast),
      status_writer_(participant_),
      harvest_writer_(participant_),
      fault_writer_(participant_),
      waitset_(participant_),
      bus_(hardware::MakeJointBus(options.config.servo_bus(), options.config.arm())),
      tools_(hardware::MakeToolDrivers(options.config.tools())),
      controller_(options.config, dds::kWireVersion),
      journal_(options.state_dir, options.config.robot_id()),
      journal_writer_(journal_),
      harvest_log_writer_(
          options.keep_harvest_log
              ? std::make_unique<harvest_log::HarvestLogWriter>(
                    options.state_dir / ("harvest-log-" + options.config.robot_id() + ".sqlite"),
                    options.harvest_log_retention, [] { return dds::WallClockMicros(); })
              : nullptr),
      harvest_log_(harvest_log_writer_ ? static_cast<harvest_log::RowSink&>(*harvest_log_writer_)
                                       : no_harvest_log_,
                   kinematics::ArmModel::FromConfig(options.config.arm())) {
  controller_.RecordPhasesBeforeActing();
  waitset_.AttachData(targets_.handle(), kWakeTargets);
  waitset_.AttachData(commands_.handle(), kWakeCommands);
  waitset_.AttachData(gestures_.handle(), kWakeGestures);
  const std::string& id = options.config.robot_id();
  joint_state_ = dds::MakeSample<handpick_JointState>(id);
  status_ = dds::MakeSample<handpick_RobotStatus>(id);
  fault_ = dds::MakeSample<handpick_Fault>(id);
  harvest_ = dds::MakeSample<handpick_HarvestEvent>(id);
  BringUpHardware();
}

RobotNode::~RobotNode() {
  harvest_log_.FlushSession();  // the writer commits it before it stops
  tools_->Close();
  bus_->Close();
}

std::optional<JointVector> RobotNode::TryBringUpBus(std::string* failure) {
  const auto failed = [&](const char* step, hardware::BusStatus status) {
    *failure = std::string(step) + " (" + std::string(hardware::BusStatusName(status)) + ")";
    if (const std::string_view servos = bus_->bring_up_failures(); !servos.empty()) {
      *failure += ": " + std::string(servos);
    }
    return std::nullopt;
  };
  if (const auto s = bus_->Configure(); s != hardware::BusStatus::kOk) {
    return failed("configure", s);
  }
  // Read the servos' actual positions before torque: the arm starts where it is, also after a
  // crash mid-motion, and two agreeing reads keep one corrupted reply from becoming the goal.
  const std::optional<JointVector> agreed = ReadAgreedPositions(*bus_, {}, &feedback_);
  if (!agreed)
    return failed("some joint gave no two agreeing position reads", feedback_[0].last_status);
  // Hold the measured position first so enabling torque cannot move the arm.
  hardware::JointGoals hold{};
  for (int j = 0; j < 4; ++j) hold[j] = {(*agreed)[j], 0.0};
  if (const auto s = bus_->SetTorque(true); s != hardware::BusStatus::kOk) {
    return failed("torque on", s);
  }
  if (const auto s = bus_->WriteGoals(hold); s != hardware::BusStatus::kOk) {
    return failed("holding goals", s);
  }
  return agreed;
}

void RobotNode::BringUpHardware() {
  auto log = logging::Get("robot.hardware");
  std::string failure;
  std::optional<JointVector> measured;
  for (int attempt = 1; attempt <= kBringUpAttempts && !measured; ++attempt) {
    measured = TryBringUpBus(&failure);
    if (!measured) {
      log->warn("servo bus {}: bring-up attempt {}/{} failed: {}", bus_->name(), attempt,
                kBringUpAttempts, failure);
      std::this_thread::sleep_for(kBringUpPause);  // late replies of the failed try drain
    }
  }
  if (!measured) {
    throw std::runtime_error("servo bus " + std::string(bus_->name()) + ": " + failure +
                             "; check power, wiring, IDs, baud and noise with handpick-dxl scan");
  }
  const std::int64_t now = dds::MonotonicMicros();
  if (tools_->Open(ToolTime(now)) != hardware::ToolStatus::kOk) {
    throw std::runtime_error("tool drivers " + std::string(tools_->name()) + ": " +
                             std::string(tools_->last_error()));
  }
  controller_.Start(*measured, now);
  ReportInterruptedPick(now);
  log->info("{} ready on {} with tools {}; holding at the measured joints",
            options_.config.robot_id(), bus_->name(), tools_->name());
}

void RobotNode::ReportInterruptedPick(std::int64_t now_us) {
  PickRecord record;
  const JournalRead read = journal_.Read(&record);
  if (read == JournalRead::kNone || (read == JournalRead::kRecord && !record.in_progress())) {
    return;
  }
  controller_.HoldAfterInterruptedPick(now_us);
  PublishInterruptedPick(record, read);
  // The journal keeps the interrupted pick until the operator's fault reset: a second crash
  // before it reports the pick again instead of forgetting it.
  journaled_ = record;
  interrupted_pick_held_ = true;
}

void RobotNode::PublishInterruptedPick(const PickRecord& record, JournalRead read) {
  const std::string phase =
      read == JournalRead::kRecord ? std::string(HarvestPhaseName(record.phase)) : "unknown";
  const std::string what = "pick " + std::to_string(record.pick_number) +
                           " interrupted by restart in phase " + phase +
                           "; check the gripper, then fault-reset";
  harvest_.pick_number = record.pick_number;
  harvest_.phase = ToWire(record.phase);
  harvest_.outcome = handpick_OUTCOME_INTERRUPTED;
  harvest_.duration_us = 0;
  harvest_.time_us = dds::WallClockMicros();
  harvest_.session_id = record.session_id;  // the interrupted session's, for its station
  NoteOperator("", "");                     // the journal does not keep them
  dds::SetText(harvest_.reason, what);
  Send(harvest_writer_, harvest_);
  fault_.seq = ++fault_seq_;
  fault_.code = handpick_FAULT_PICK_INTERRUPTED;
  fault_.severity = handpick_SEVERITY_ERROR;
  fault_.active = true;
  fault_.joint_index = -1;
  fault_.time_us = harvest_.time_us;
  fault_.session_id = record.session_id;
  dds::SetText(fault_.text, what);
  Send(fault_writer_, fault_);
  logging::Get("robot.journal")->warn("{} (journal {})", what, journal_.path().string());
}

void RobotNode::JournalPick() {
  const ControllerStatus& status = controller_.status();
  if (interrupted_pick_held_) {
    if (status.safety.fault_latched) return;  // not reset yet: the record stays
    interrupted_pick_held_ = false;           // reset: the journal may say "no pick" again
    journaled_ = {status.pick_number, HarvestPhase::kIdle, 0, dds::WallClockMicros(),
                  served_session_id_};
    journal_post_pending_ = true;
  }
  const HarvestPhase phase = status.phase_to_record;
  if (phase != journaled_.phase || status.pick_number != journaled_.pick_number) {
    const std::int64_t wall = dds::WallClockMicros();
    const bool starting = !journaled_.in_progress() && phase != HarvestPhase::kIdle;
    journaled_ = {status.pick_number, phase, starting ? wall : journaled_.started_time_us, wall,
                  starting ? served_session_id_ : journaled_.session_id};
    journal_post_pending_ = true;
  }
  if (journal_post_pending_ && journal_writer_.TryPost(journaled_)) journal_post_pending_ = false;
}

void RobotNode::ActOnJournaledPhase(std::int64_t now_us) {
  const ControllerStatus& status = controller_.status();
  if (status.phase == status.phase_to_record || journal_post_pending_) return;
  if (journaled_.phase == status.phase_to_record && journaled_.pick_number == status.pick_number &&
      journal_writer_.Settled(journaled_)) {
    controller_.ConfirmPhaseRecorded(now_us);
  }
}

int RobotNode::Run(const std::atomic<bool>& stop) {
  const std::int64_t period = PeriodUs(options_.config.control().loop_rate_hz());
  const std::int64_t start = dds::MonotonicMicros();
  const std::int64_t end = options_.run_seconds > 0
                               ? start + static_cast<std::int64_t>(options_.run_seconds * 1e6)
                               : INT64_MAX;
  std::int64_t next_tick = start + period;
  last_cycle_us_ = start;
  systemd_.Ready();  // a Type=notify unit counts as started from here
  while (!stop.load(std::memory_order_relaxed)) {
    std::int64_t now = dds::MonotonicMicros();
    if (now >= end) break;
    const auto woke =
        waitset_.Wait(std::chrono::microseconds(std::max<std::int64_t>(0, next_tick - now)));
    now = dds::MonotonicMicros();
    const bool periodic = now >= next_tick;
    if (periodic) {
      next_tick += period;
      if (next_tick <= now) {  // fell behind by a whole period: count it, do not catch up
        ++overruns_;
        next_tick = now + period;
      }
    }
    if (woke.ok() || periodic) Cycle(now, periodic);
    // The watchdog hears from the periodic cycle only: a stalled loop gets the unit restarted.
    if (periodic) systemd_.PetWatchdogIfDue(now);
  }
  systemd_.Stopping();
  logging::Get("robot")->info("stopping: {} picks, {} bus failures, {} loop overruns",
                              controller_.status().fruits_picked, bus_failures_, overruns_);
  joint_state_writer_.LogWatcherLosses("robot");
  return app::kExitOk;
}

void RobotNode::Cycle(std::int64_t now_us, bool periodic) {
  TakeCommands(now_us);
  TakeGestures(now_us);
  TakeTargets(now_us);
  if (periodic) ReadServos(now_us);
  const double dt_s = static_cast<double>(now_us - last_cycle_us_) / 1e6;
  last_cycle_us_ = now_us;
  ActOnJournaledPhase(now_us);
  last_output_ = controller_.Tick(now_us, dt_s);
  JournalPick();
  WriteActuators(last_output_, now_us);
  Publish(now_us, periodic);
}

void RobotNode::TakeTargets(std::int64_t now_us) {
  const auto taken = targets_.Take();
  if (!taken.ok()) return;
  for (const handpick_TargetPose& pose : taken->samples) {
    TargetSample sample = ToTargetSample(pose);
    // Stamps out of any real range (corrupt, hostile) are refused by the validator; their age
    // is not computed (its arithmetic could overflow).
    if (IsPlausible(sample)) sample.age_us = link_timing_.AgeOf(pose, now_us);
    const TargetVerdict verdict = controller_.OnTarget(sample, now_us);
    if (verdict == TargetVerdict::kAccept || verdict == TargetVerdict::kNoHand) {
      if (pose.session_id != served_session_id_) NoteOperator("", "");  // not known yet
      served_session_id_ = pose.session_id;
      // A new station's clock: the applied target's stamps no longer convert.
      if (link_timing_.Learn(pose, now_us)) applied_capture_mono_us_ = 0;
    }
    if (verdict == TargetVerdict::kAccept && controller_.status().has_target) {
      pending_target_seq_ = pose.seq;
      pending_capture_time_us_ = pose.capture_time_us;
      pending_capture_mono_us_ = pose.capture_mono_us;
    }
  }
}

// Emergency stops first, whatever their place in the batch or their sequence number, and
// outside the sequence gate: a stop must never wait for (or be refused behind) an earlier
// command the link lost. Applying one twice is harmless; each is logged once.
void RobotNode::TakeCommands(std::int64_t now_us) {
  const auto taken = commands_.Take();
  if (!taken.ok()) return;
  for (const handpick_OperatorCommand& command : taken->samples) {
    if (command.kind == handpick_CMD_EMERGENCY_STOP && Admissible(command)) {
      ApplyEmergencyStop(command, now_us);
    }
  }
  auto log = logging::Get("robot.commands");
  for (const handpick_OperatorCommand& command : taken->samples) {
    if (command.kind == handpick_CMD_EMERGENCY_STOP || !Admissible(command)) continue;
    if (const dds::GateDecision gate = command_gate_.Admit(command); !gate.accepted()) {
      LogGateRefusal("command", command.seq, dds::TextOf(command.station_id), gate);
      continue;
    }
    NoteApplied(command.session_id, command.seq);
    NoteOperator(command.station_id, command.operator_name);
    if (command.kind == handpick_CMD_SET_HARVEST_GESTURE) {
      harvest_gesture_ = command.harvest_gesture;
      continue;
    }
    const auto kind = ToCommandKind(command.kind);
    if (!kind) continue;
    const CommandResult result = controller_.OnCommand(*kind, command.speed_fraction, now_us);
    log->info("command {} #{} from {}: {}{}", CommandKindName(*kind), command.seq,
              dds::TextOf(command.station_id),
              result.applied ? "applied" : "refused: ", result.reason);
  }
}

// The station and operator of the session served, from its last applied command or gesture:
// the harvest events name them, so each pick in a harvest log has its operator.
void RobotNode::NoteOperator(const char* station_id, const char* operator_name) {
  dds::SetText(harvest_.station_id, station_id);
  dds::SetText(harvest_.operator_name, operator_name);
}

// Commands, gestures and stops come on three streams, so their sequence numbers can arrive out
// of order: the status shows the highest applied of the session served.
void RobotNode::NoteApplied(std::uint64_t session_id, std::uint64_t seq) {
  served_session_id_ = session_id;
  if (session_id != last_command_session_id_) {
    last_command_session_id_ = session_id;
    last_command_seq_ = seq;
  } else {
    last_command_seq_ = std::max(last_command_seq_, seq);
  }
}

bool RobotNode::Admissible(const handpick_OperatorCommand& command) {
  if (dds::CheckWireVersion(command) != dds::WireCheck::kMatch) {
    logging::Get("robot.commands")->error("{}", dds::DescribeWireMismatch(command));
    return false;
  }
  if (!IsPlausibleStamp(command.session_id, command.seq, command.time_us)) {
    RefuseImplausible("command", command.session_id, command.seq, command.time_us);
    return false;
  }
  return true;
}

void RobotNode::ApplyEmergencyStop(const handpick_OperatorCommand& command, std::int64_t now_us) {
  const bool repeat =
      command.session_id == last_estop_session_id_ && command.seq == last_estop_seq_;
  last_estop_session_id_ = command.session_id;
  last_estop_seq_ = command.seq;
  const CommandResult result =
      controller_.OnCommand(CommandKind::kEmergencyStop, command.speed_fraction, now_us);
  // A stop is obeyed from any session (a late one of a replaced station too), but only one of
  // the session served counts in the status.
  if (last_command_session_id_ == 0 || command.session_id == last_command_session_id_) {
    NoteApplied(command.session_id, command.seq);
  }
  if (!repeat) {
    logging::Get("robot.commands")
        ->warn("command e-stop #{} from {}: {}{}", command.seq, dds::TextOf(command.station_id),
               result.applied ? "applied" : "refused: ", result.reason);
  }
}

void RobotNode::RefuseImplausible(const char* what, std::uint64_t session_id, std::uint64_t seq,
                                  std::int64_t time_us) {
  ++commands_refused_;
  if (refusal_log_.Allow(std::chrono::steady_clock::now())) {
    logging::Get("robot.commands")
        ->error("{} refused: implausible session {} / seq {} / time {} us (corrupt or hostile "
                "sender; {} refused so far)",
                what, session_id, seq, time_us, commands_refused_);
  }
}

// A duplicate is DDS redelivering what was applied (debug); a replaced session or a stale
// sequence number is worth a line, throttled, since the operator's input is being ignored.
void RobotNode::LogGateRefusal(const char* what, std::uint64_t seq, std::string_view station_id,
                               const dds::GateDecision& gate) {
  auto log = logging::Get("robot.commands");
  if (gate.verdict == dds::GateVerdict::kDuplicate) {
    log->debug("{} #{} from {} ignored: duplicate", what, seq, station_id);
  } else if (refusal_log_.Allow(std::chrono::steady_clock::now())) {
    log->warn("{} #{} from {} ignored: {} (a station restarted since, or the link reordered)", what,
              seq, station_id, dds::GateVerdictName(gate.verdict));
  }
}

void RobotNode::TakeGestures(std::int64_t now_us) {
  const auto taken = gestures_.Take();
  if (!taken.ok()) return;
  for (const handpick_GestureEvent& gesture : taken->samples) {
    if (dds::CheckWireVersion(gesture) != dds::WireCheck::kMatch) continue;
    if (!IsPlausibleStamp(gesture.session_id, gesture.seq, gesture.time_us)) {
      RefuseImplausible("gesture", gesture.session_id, gesture.seq, gesture.time_us);
      continue;
    }
    if (const dds::GateDecision gate = gesture_gate_.Admit(gesture); !gate.accepted()) {
      LogGateRefusal("gesture", gesture.seq, dds::TextOf(gesture.station_id), gate);
      continue;
    }
    NoteApplied(gesture.session_id, gesture.seq);
    NoteOperator(gesture.station_id, gesture.operator_name);
    if (gesture.kind != handpick_GESTURE_HARVEST) continue;
    const CommandResult result = controller_.OnHarvestGesture(now_us);
    logging::Get("robot.commands")
        ->info("harvest gesture #{}: {}{}", gesture.seq,
               result.applied ? "pick started" : "refused: ", result.reason);
  }
}

void RobotNode::ReadServos(std::int64_t now_us) {
  if (bus_->ReadStates(&feedback_) != hardware::BusStatus::kOk) ++bus_failures_;
  controller_.OnFeedback(feedback_, now_us);
}

void RobotNode::WriteActuators(const ControlOutput& output, std::int64_t now_us) {
  hardware::JointGoals goals;
  for (int j = 0; j < 4; ++j) goals[j] = {output.setpoint[j], output.speed_rad_s[j]};
  if (bus_->state() == hardware::BusState::kTorqueOn &&
      bus_->WriteGoals(goals) == hardware::BusStatus::kOk && pending_target_seq_ != 0) {
    applied_target_seq_ = pending_target_seq_;
    applied_capture_time_us_ = pending_capture_time_us_;
    applied_capture_mono_us_ = pending_capture_mono_us_;
    goal_write_time_us_ = dds::WallClockMicros();
    goal_write_mono_us_ = dds::MonotonicMicros();  // after the bus exchange, not the cycle's start
    pending_target_seq_ = 0;
  }
  const auto when = ToolTime(now_us);
  bool tools_ok = tools_->SetGripperAngle(output.tools.gripper_deg) == hardware::ToolStatus::kOk &&
                  tools_->SetWristTwistAngle(output.tools.twist_deg) == hardware::ToolStatus::kOk;
  tools_ok =
      tools_->SetCutter(output.tools.cutter_on, when) == hardware::ToolStatus::kOk && tools_ok;
  const hardware::ToolStatus update = tools_->Update(when);
  if ((!tools_ok || update == hardware::ToolStatus::kIoError) &&
      controller_.status().mode != RobotMode::kSafeStop) {
    controller_.OnToolFault(tools_->last_error(), now_us);
  }
}

void RobotNode::Publish(std::int64_t now_us, bool periodic) {
  if (periodic && now_us >= next_joint_state_us_) {
    next_joint_state_us_ = now_us + PeriodUs(options_.config.control().joint_state_rate_hz());
    joint_state_.seq = ++joint_state_seq_;
    joint_state_.time_us = dds::WallClockMicros();
    const OperatorLinkTiming::Latency latency =
        link_timing_.HandToGoal(applied_capture_mono_us_, goal_write_mono_us_);
    FillJointState({.feedback = &feedback_,
                    .output = &last_output_,
                    .applied_target_seq = applied_target_seq_,
                    .applied_target_capture_time_us = applied_capture_time_us_,
                    .goal_write_time_us = goal_write_time_us_,
                    .applied_target_capture_mono_us = applied_capture_mono_us_,
                    .goal_write_mono_us = goal_write_mono_us_,
                    .latency_us = latency.us,
                    .latency_uncertainty_us = latency.uncertainty_us},
                   &joint_state_);
    link_timing_.FillEcho(dds::MonotonicMicros(),
                          &joint_state_);  // as close to the write as can be
    Send(joint_state_writer_, joint_state_);
  }
  PublishStatus(now_us);
  PublishEvents();
}

void RobotNode::PublishStatus(std::int64_t now_us) {
  handpick_RobotStatus next = status_;
  FillStatus(controller_.status(), harvest_gesture_, last_command_seq_, &next);
  next.last_command_session_id = last_command_session_id_;
  if (!StatusChanged(next, status_) && now_us < next_status_us_) return;
  next.servo_timeouts = next.servo_corrupt_replies = next.servo_error_replies = 0;
  for (const hardware::JointFeedback& joint : feedback_) {
    next.servo_timeouts += joint.timeouts;
    next.servo_corrupt_replies += joint.corrupt_replies;
    next.servo_error_replies += joint.servo_errors;
  }
  next_status_us_ = now_us + PeriodUs(options_.config.control().status_rate_hz());
  next.seq = ++status_seq_;
  next.time_us = dds::WallClockMicros();
  next.last_pick_time_us = controller_.status().last_pick_time_us == 0
                               ? 0
                               : next.time_us - (now_us - controller_.status().last_pick_time_us);
  status_ = next;
  Send(status_writer_, status_);
}

template <typename AnyWriter, typename Sample>
void RobotNode::Send(AnyWriter& writer, const Sample& sample) {
  NoteWrite(writer.Write(sample));
  if (harvest_log_writer_) harvest_log_.Add(sample);
}

void RobotNode::NoteWrite(const dds::Status& written) {
  if (written.ok()) return;
  ++write_failures_;
  if (write_log_throttle_.Allow(std::chrono::steady_clock::now())) {
    logging::Get("robot.dds")
        ->warn("{} ({} write failures so far)", written.ToString(), write_failures_);
  }
}

void RobotNode::PublishEvents() {
  ControllerEvent event;
  auto log = logging::Get("robot.events");
  while (controller_.PopEvent(&event)) {
    const std::int64_t wall = dds::WallClockMicros();
    if (event.kind == EventKind::kFault) {
      FillFault(event, ++fault_seq_, &fault_);
      fault_.time_us = wall;
      fault_.session_id = served_session_id_;
      Send(fault_writer_, fault_);
      if (event.code == FaultCode::kNone) {
        log->info("{}", event.message());  // a notice (self-check line, engaging)
      } else {
        log->warn("fault {}: {}", FaultCodeName(event.code), event.message());
      }
    } else {
      FillHarvestEvent(event, &harvest_);
      harvest_.time_us = wall;
      harvest_.session_id = served_session_id_;
      Send(harvest_writer_, harvest_);
      log->info("{}", event.message());
    }
  }
}

}  // namespace handpick::robot
