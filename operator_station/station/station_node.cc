#include "operator_station/station/station_node.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "operator_station/console/console_access.h"
#include "operator_station/sources/hand_source_factory.h"
#include "operator_station/station/self_check_line.h"
#include "operator_station/station/station_wire.h"
#include "shared/app/program.h"
#include "shared/app/thread_priority.h"
#include "shared/dds/session_history.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/logging/logging.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::station {
namespace {

using sources::SteadyNowUs;

enum RobotWake : dds::WaitToken { kWakeStatus = 1, kWakeJoints, kWakeHarvest, kWakeFault };

StationCoreOptions CoreOptions(const StationOptions& options,
                               const sources::HandSourceInterface& source) {
  return {.robot_id = options.config.robot_id(),
          .station_id = options.station_id,
          .session_id = dds::NewSessionId(),
          .operator_name = options.config.operator_name(),
          .script = options.script,
          .auto_start = options.auto_start,
          .exit_when_done = options.exit_when_done,
          .duration_s = options.duration_s,
          .fruits_to_pick = source.FruitsToPick()};
}

}  // namespace

StationNode::StationNode(StationOptions options)
    : options_(std::move(options)),
      participant_(dds::MakeParticipant(options_.dds)),
      target_writer_(participant_, app::ServeWatchersLast),
      gesture_writer_(participant_),
      command_writer_(participant_),
      estop_writer_(participant_),
      hand_writer_(participant_, app::ServeWatchersLast),
      status_reader_(participant_,
                     {.robot_id = options_.config.robot_id(), .max_samples_per_take = 4}),
      joint_reader_(participant_,
                    {.robot_id = options_.config.robot_id(), .max_samples_per_take = 64}),
      harvest_reader_(participant_, {.robot_id = options_.config.robot_id()}),
      fault_reader_(participant_, {.robot_id = options_.config.robot_id()}),
      robot_waitset_(participant_),
      source_(sources::MakeHandSource(options_.config.hand())),
      core_(CoreOptions(options_, *source_), *this),
      pipeline_(options_.config.hand()) {
  robot_waitset_.AttachData(status_reader_.handle(), kWakeStatus);
  robot_waitset_.AttachData(joint_reader_.handle(), kWakeJoints);
  robot_waitset_.AttachData(harvest_reader_.handle(), kWakeHarvest);
  robot_waitset_.AttachData(fault_reader_.handle(), kWakeFault);
  logging::Get("station")->info("station '{}' for robot '{}' on domain {}: {}", options_.station_id,
                                options_.config.robot_id(), options_.dds.domain_id,
                                source_->Describe());
  StartConsole();
}

StationNode::~StationNode() {
  if (console_) console_->Stop();
  hand_stop_ = true;
  if (hand_thread_.joinable()) hand_thread_.join();
}

void StationNode::HandLoop() {
  auto log = logging::Get("station.hand");
  hand::HandFrame frame;
  while (!hand_stop_) {
    if (!hand_started_ || source_ended_) {
      // Before the start and after the end the robot still hears the station: no hand.
      PublishHeartbeat();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const RobotActivity robot = robot_activity_.load(std::memory_order_relaxed);
    source_->SetRobotBusy(robot.busy);
    source_->SetArmMoving(robot.arm_moving);
    const sources::SourceStatus status = source_->Next(&frame, std::chrono::milliseconds(100));
    NoteSourceState(source_->State());
    if (status == sources::SourceStatus::kFrame) {
      last_source_time_us_ = frame.timestamp_us;
      PublishFrame(frame, SteadyNowUs());
    } else if (status == sources::SourceStatus::kEnd || status == sources::SourceStatus::kError) {
      if (status == sources::SourceStatus::kError) {
        log->error("hand source: {}", source_->Health().last_error);
      }
      source_ended_ = true;
    }
  }
  PublishHeartbeat();  // the hand is gone: tell the robot rather than leave it to the deadline
}

// The state's name is a literal: copied for the status line and the console only on a change.
void StationNode::NoteSourceState(sources::SourceState state) {
  if (state == last_source_state_) return;
  last_source_state_ = state;
  std::lock_guard lock(shared_mutex_);
  source_state_ = std::string(sources::ToString(state));
}

void StationNode::StampTarget(std::int64_t capture_mono_us, handpick_TargetPose* pose) {
  pose->capture_mono_us = capture_mono_us;
  {
    std::lock_guard lock(shared_mutex_);
    pose->echo_robot_mono_us = echo_robot_mono_us_;
    pose->echo_receive_mono_us = echo_receive_mono_us_;
  }
  pose->send_time_us = dds::WallClockMicros();
  pose->send_mono_us = SteadyNowUs();
}

void StationNode::PublishFrame(const hand::HandFrame& frame, std::int64_t capture_mono_us) {
  const std::int64_t capture_wall_us = dds::WallClockMicros();
  pipeline_.Process(frame, &output_);
  handpick_TargetPose pose = MakeTargetPose(core_.identity(), ++target_seq_, frame.timestamp_us);
  pose.capture_time_us = capture_wall_us;
  FillHandTarget(frame, output_, &pose);
  StampTarget(capture_mono_us, &pose);
  NoteWrite(target_writer_.Write(pose));
  for (const hand::GestureEvent& event : output_.events) {
    const handpick_GestureKind kind = GestureToSend(event.type);
    if (kind != handpick_GESTURE_NONE) SendGesture(kind, pose.send_time_us);
  }
  {
    std::lock_guard lock(shared_mutex_);
    hand_present_ = pose.hand_present;
    if (output_.target) last_target_m_ = output_.target->position_m;
  }
  PublishHandSample(frame);
}

// For monitors, at hand_sample_rate_hz rather than the source's rate.
void StationNode::PublishHandSample(const hand::HandFrame& frame) {
  const std::int64_t now = SteadyNowUs();
  if (now < next_hand_sample_us_) return;
  next_hand_sample_us_ = now + static_cast<std::int64_t>(1e6 / options_.hand_sample_rate_hz);
  NoteWrite(hand_writer_.Write(MakeHandFrameSample(options_.config.robot_id(), frame)));
}

void StationNode::NoteWrite(const dds::Status& written) {
  if (written.ok()) return;
  const auto failures = ++write_failures_;
  if (failures == 1 || failures % 1000 == 0) {
    logging::Get("station.dds")
        ->warn("{} ({} write failures so far)", written.ToString(), failures);
  }
}

void StationNode::PublishHeartbeat() {
  // The source's clock, so it is never "stale".
  handpick_TargetPose pose = MakeTargetPose(core_.identity(), ++target_seq_, last_source_time_us_);
  pose.capture_time_us = dds::WallClockMicros();
  StampTarget(SteadyNowUs(), &pose);
  NoteWrite(target_writer_.Write(pose));
}

void StationNode::Write(handpick_OperatorCommand& command) {
  command.time_us = dds::WallClockMicros();
  if (command.kind == handpick_CMD_EMERGENCY_STOP) {  // its own writer: it never waits here
    SendNow(command, false);
    return;
  }
  RetryUnsent();
  if (unsent_count_ == 0 && SendNow(command, false)) return;
  HoldUnsent(command);
}

bool StationNode::SendNow(const handpick_OperatorCommand& command, bool retry) {
  const bool estop = command.kind == handpick_CMD_EMERGENCY_STOP;
  const dds::Status written = (estop ? estop_writer_ : command_writer_).Write(command);
  auto log = logging::Get("station");
  if (written.ok()) {
    log->info("sent {} (#{}){}", CommandName(command.kind), command.seq, retry ? " on retry" : "");
  } else if (!retry) {
    log->warn("command {} (#{}) not sent yet: {}; {}", CommandName(command.kind), command.seq,
              written.ToString(), estop ? "press again" : "retried each cycle, in order");
  }
  return written.ok();
}

void StationNode::HoldUnsent(const handpick_OperatorCommand& command) {
  if (unsent_count_ == kUnsentCapacity) {
    logging::Get("station")->error(
        "command {} (#{}) dropped: {} commands wait for the link already",
        CommandName(command.kind), command.seq, kUnsentCapacity);
    return;
  }
  unsent_[unsent_count_++] = command;
}

void StationNode::RetryUnsent() {
  std::size_t sent = 0;
  while (sent < unsent_count_ && SendNow(unsent_[sent], true)) ++sent;
  std::move(unsent_.begin() + sent, unsent_.begin() + unsent_count_, unsent_.begin());
  unsent_count_ -= sent;
}

void StationNode::SendGesture(handpick_GestureKind kind, std::int64_t time_us) {
  const handpick_GestureEvent gesture =
      MakeGesture(core_.identity(), core_.NextSeq(), kind, time_us);
  if (const dds::Status written = gesture_writer_.Write(gesture); !written.ok()) {
    logging::Get("station")->error("gesture not sent: {}", written.ToString());
  }
  if (kind == handpick_GESTURE_HARVEST) {
    std::lock_guard lock(shared_mutex_);
    ++harvest_gestures_;
  }
}

void StationNode::WaitForRobot(std::chrono::milliseconds timeout) {
  (void)robot_waitset_.Wait(timeout);  // an error or a timeout: take what is there anyway
  PollRobot();
}

void StationNode::TakeJointStates() {
  const auto taken = joint_reader_.Take();
  if (!taken.ok()) return;
  const std::int64_t now = SteadyNowUs();
  for (const handpick_JointState& state : taken->samples) {
    if (refused_.Admit(state, now)) core_.OnJointState(state, now);
  }
  if (!taken->samples.empty() && core_.joint_state().mono_us != 0) {
    std::lock_guard lock(shared_mutex_);
    echo_robot_mono_us_ = core_.joint_state().mono_us;
    echo_receive_mono_us_ = now;
  }
}

void StationNode::PollRobot() {
  const std::int64_t now = SteadyNowUs();
  if (const auto taken = status_reader_.Take();
      taken.ok() && taken->latest() && refused_.Admit(*taken->latest(), now)) {
    core_.OnStatus(*taken->latest());
  }
  TakeJointStates();
  if (const auto taken = harvest_reader_.Take(); taken.ok()) {
    for (const handpick_HarvestEvent& event : taken->samples) {
      if (!refused_.Admit(event, now) || !core_.OnHarvestEvent(event)) continue;
      logging::Get("station.robot")->info("{}", dds::TextOf(event.reason));
    }
  }
  if (const auto taken = fault_reader_.Take(); taken.ok()) {
    for (const handpick_Fault& fault : taken->samples) {
      if (!refused_.Admit(fault, now) || !core_.OnFault(fault)) continue;
      auto log = logging::Get("station.robot");
      if (fault.code == handpick_FAULT_NONE) {  // a notice: a self-check line or question, engaging
        log->info("robot: {}", dds::TextOf(fault.text));
        continue;
      }
      log->log(fault.severity >= handpick_SEVERITY_ERROR ? spdlog::level::err : spdlog::level::warn,
               "robot fault: {}", dds::TextOf(fault.text));
    }
  }
  ReportRefusedSamples(now);
}

void StationNode::ReportRefusedSamples(std::int64_t now_us) {
  if (const std::uint64_t dropped = refused_.TakeReport(now_us)) {
    logging::Get("station.robot")
        ->error("{}", wire::RefusedReportText(dropped, "robot '" + options_.config.robot_id() + "'",
                                              refused_.latest()));
  }
}

void StationNode::StartConsole() {
  if (options_.console_port == 0) return;
  const std::string bind_flag = "--console-bind " + options_.console_bind;
  web::PreparedAccess access;
  try {
    access = web::PrepareAccess(
        console::WebAccessSettings(options_.config, options_.console_bind, true));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(bind_flag + ": " + e.what());
  }
  console::ConsoleOptions console_options;
  console_options.bind_address = options_.console_bind;
  console_options.port = options_.console_port;
  console_options.robot_id = options_.config.robot_id();
  console_options.title = "handpick console (" + options_.station_id + ")";
  console_options.geometry = console::GeometryFrom(options_.config);
  console_options.ice_servers = console::IceServersJson(options_.config.webrtc());
  console_options.access = access.policy;
  console_options.tls = access.tls;
  console_options.source_state = [this] {
    std::lock_guard lock(shared_mutex_);
    return source_state_;
  };
  console_ = std::make_unique<console::ConsoleService>(
      participant_, console_options,
      [this](const console::ConsoleCommand& command) { return OnConsoleCommand(command); });
  try {
    console_->Start();
  } catch (const std::runtime_error& e) {
    console_.reset();
    OnConsoleStartFailed(e.what());
    return;
  }
  AnnounceConsole(access);
}

// Only a busy default port on loopback turns the console off with a warning: a port asked for,
// a LAN address or a certificate that does not load is the operator's request and fails loudly.
void StationNode::OnConsoleStartFailed(const std::string& why) {
  if (options_.console_port_explicit) {
    throw std::invalid_argument("--console-port " + std::to_string(options_.console_port) + ": " +
                                why);
  }
  if (!web::IsLoopbackAddress(options_.console_bind) || why.find("TLS") != std::string::npos) {
    throw std::invalid_argument("--console-bind " + options_.console_bind + ": " + why);
  }
  if (why.find("in use") != std::string::npos) {
    logging::Get("console")->warn(
        "console port {} is in use: console off; pass --console-port N to choose",
        options_.console_port);
  } else {
    logging::Get("console")->warn("console off: {}; pass --console-port N or --console-bind ADDR",
                                  why);
  }
}

// On stderr whatever the log level (the demo runs at warn): without this line nobody can open
// the console.
void StationNode::AnnounceConsole(const web::PreparedAccess& access) {
  const std::vector<std::string> urls =
      web::OpenUrls(access, options_.console_bind, console_->port());
  web::AnnounceUrls(std::cerr, "console", urls, access);
  if (urls.empty()) return;
  try {
    console::WriteUrlFile(console::ConsoleUrlFile(false), urls.front());
  } catch (const std::runtime_error& e) {
    logging::Get("console")->warn("{}; the console's URL is only on stderr", e.what());
  }
}

console::CommandReply StationNode::OnConsoleCommand(const console::ConsoleCommand& command) {
  const auto kind = CommandByName(command.name);
  if (!kind) return {false, "unknown command '" + command.name + "'"};
  if (!console_inbox_.Push({*kind, command.value})) {
    return {false, "station busy: " + std::to_string(ConsoleCommandInbox::kCapacity) +
                       " commands already waiting; try again"};
  }
  return {true, std::string(command.name) + " queued for the robot"};
}

void StationNode::LogConsoleCounters() const {
  if (!console_) return;
  const console::ConsoleCounters c = console_->counters();
  logging::Get("console")->info(
      "console: {} snapshots, {} messages ({:.1f} kB) to pages, {} dropped, {} commands "
      "accepted, {} refused",
      c.snapshots, c.messages_sent, static_cast<double>(c.bytes_sent) / 1e3, c.messages_dropped,
      c.commands_accepted, c.commands_refused);
}

void StationNode::DrainConsoleCommands() {
  console_inbox_.Drain([this](const QueuedCommand& c) { core_.SendCommand(c.kind, c.value); });
}

bool StationNode::CommandReaderMatched() const {
  const auto matched = command_writer_.Matched();
  return matched.ok() && matched->current_count > 0;
}

std::int64_t StationNode::Cycle() {
  RetryUnsent();
  DrainConsoleCommands();  // an e-stop from the console must not wait for the start-up
  WaitForRobot(std::chrono::milliseconds(20));  // a key waits at most this long too
  const std::int64_t now = SteadyNowUs();
  const bool waiting_for_robot = core_.phase() == SessionPhase::kWaitingForRobot;
  core_.Tick({.now_us = now,
              .source_ended = source_ended_,
              .command_reader_matched = waiting_for_robot && CommandReaderMatched()});
  robot_activity_.store({.busy = core_.robot_busy(), .arm_moving = core_.arm_moving()},
                        std::memory_order_relaxed);
  return now;
}

bool StationNode::AutoStart(const std::atomic<bool>& stop) {
  logging::Get("station")->info("waiting for robot '{}' on domain {}", options_.config.robot_id(),
                                options_.dds.domain_id);
  while (!stop && core_.starting()) HintWhileNoRobot(Cycle());
  if (core_.phase() == SessionPhase::kGaveUp) {
    logging::Get("station")->error("{} waiting {:.0f} s for {}",
                                   core_.StartupCutByDuration() ? "--duration ended" : "gave up",
                                   core_.StartupWaitTimeoutS(), core_.StartupWaitWhat());
  }
  return core_.phase() == SessionPhase::kRunning;
}

namespace {
// How often the station repeats what to check while it has not seen the robot.
constexpr std::int64_t kNoRobotHintUs = 5'000'000;
}  // namespace

void StationNode::HintWhileNoRobot(std::int64_t now_us) {
  if (core_.robot_seen()) return;
  if (next_robot_hint_us_ == 0) next_robot_hint_us_ = now_us + kNoRobotHintUs;
  if (now_us < next_robot_hint_us_) return;
  next_robot_hint_us_ = now_us + kNoRobotHintUs;
  const dds::DdsFlags& dds = options_.dds;
  logging::Get("station")->warn(
      "no robot '{}' on domain {} yet: is robot_server running with the same --domain, "
      "--robot-id and DDS profile ({}{}) on both machines, and UDP open between them?",
      options_.config.robot_id(), dds.domain_id,
      dds.profile.empty() ? "here: Cyclone's default or CYCLONEDDS_URI" : "here: " + dds.profile,
      dds.peers.empty() ? std::string() : fmt::format(", peers {}", fmt::join(dds.peers, " ")));
}

int StationNode::SessionExitCode() const {
  if (!options_.exit_when_done) return app::kExitOk;
  const std::string not_done = core_.WorkNotDone();
  if (not_done.empty()) return app::kExitOk;
  logging::Get("station")->error("--exit-when-done: the work was not done: {}", not_done);
  return app::kExitFailure;
}

void StationNode::HandleKey(char key) {
  const handpick_RobotStatus& robot = core_.robot_status();
  if (key == 's') {
    const double next = robot.speed_fraction < 0.45 ? 0.6 : robot.speed_fraction < 0.9 ? 1.0 : 0.3;
    core_.SendCommand(handpick_CMD_SET_SPEED, next);
    return;
  }
  if (key == 'g') {
    core_.SendCommand(handpick_CMD_SET_HARVEST_GESTURE,
                      robot.harvest_gesture == handpick_GESTURE_PINCH ? 0.0 : 1.0);
    return;
  }
  if (const auto kind = CommandByKey(key, robot.tracking_on)) core_.SendCommand(*kind, 0);
}

void StationNode::ShowStatus(bool final_line) {
  std::string source_state;
  bool hand = false;
  Eigen::Vector3d target;
  {
    std::lock_guard lock(shared_mutex_);
    source_state = source_state_;
    hand = hand_present_;
    target = last_target_m_;
  }
  const handpick_RobotStatus& robot = core_.robot_status();
  const stats::Summary latency = core_.RecentLatencyMs();
  const std::string mode =
      core_.robot_seen() ? wire::DisplayName(wire::RobotModeName(robot.mode)) : "not seen";
  const std::string phase = wire::DisplayName(wire::HarvestPhaseName(robot.harvest_phase));
  const std::string link = wire::DisplayName(wire::LinkStateName(robot.operator_link));
  const std::int64_t round_trip_us =
      std::max<std::int64_t>(core_.robot_clock().latest_round_trip_us(), 0);
  char line[448];
  std::snprintf(line, sizeof line,
                "src %-9s hand %-3s target %+.3f %+.3f %+.3f m | robot %s%s %s/%s link %s rtt "
                "%.1f ms | picked %u | latency (last 512) p50 %.2f ms p99 %.2f ms ±%.2f",
                source_state.c_str(), hand ? "yes" : "no", target.x(), target.y(), target.z(),
                mode.c_str(), robot.estop_latched ? " E-STOP" : "", phase.c_str(),
                robot.tracking_on ? "tracking" : "-", link.c_str(),
                static_cast<double>(round_trip_us) / 1000.0, robot.fruit_count, latency.p50,
                latency.p99, static_cast<double>(core_.latency_uncertainty_us()) / 1000.0);
  if (const std::string check = SelfCheckLine(robot); !check.empty()) {
    const std::size_t used = std::strlen(line);
    std::snprintf(line + used, sizeof line - used, " | %s", check.c_str());
  }
  if (refused_.count() != 0) {
    const std::size_t used = std::strlen(line);
    std::snprintf(line + used, sizeof line - used, " | %llu robot samples dropped",
                  static_cast<unsigned long long>(refused_.count()));
  }
  if (options_.interactive && !final_line) {
    std::fprintf(stderr, "\r%s\033[K", line);
  } else {
    logging::Get("station.status")->info("{}", line);
  }
}

namespace {

// Puts the terminal in non-canonical, no-echo mode for single-key commands; restores it.
class RawTerminal {
 public:
  explicit RawTerminal(bool enable) {
    if (!enable || tcgetattr(STDIN_FILENO, &saved_) != 0) return;
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }
  // A key pressed within `timeout_ms`, or 0.
  char ReadKey(int timeout_ms) const {
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    char key = 0;
    if (active_ && poll(&fd, 1, timeout_ms) > 0 && read(STDIN_FILENO, &key, 1) == 1) return key;
    if (!active_) std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    return 0;
  }

 private:
  termios saved_{};
  bool active_ = false;
};

}  // namespace

void StationNode::RunSession(const std::atomic<bool>& stop) {
  RawTerminal terminal(options_.interactive);
  if (options_.interactive) std::fprintf(stderr, "%s\n", KeyHelp().c_str());
  const std::int64_t status_period = options_.interactive ? 100'000 : 5'000'000;
  std::int64_t next_status = 0;
  while (!stop) {
    const std::int64_t now = Cycle();
    if (core_.phase() == SessionPhase::kDone) break;
    HintWhileNoRobot(now);
    if (now >= next_status) {
      ShowStatus(false);
      next_status = now + status_period;
    }
    const char key = terminal.ReadKey(0);
    if (key == 'q') break;
    if (key != 0) HandleKey(key);
  }
}

int StationNode::Run(const std::atomic<bool>& stop) {
  hand_thread_ = std::thread(&StationNode::HandLoop, this);
  core_.Start(SteadyNowUs());
  if (options_.auto_start && !AutoStart(stop)) {
    hand_stop_ = true;
    return stop ? app::kExitOk : app::kExitFailure;
  }
  hand_started_ = true;
  RunSession(stop);
  hand_stop_ = true;
  if (hand_thread_.joinable()) hand_thread_.join();
  PollRobot();
  if (options_.interactive) std::fprintf(stderr, "\n");
  ShowStatus(true);
  LogConsoleCounters();
  target_writer_.LogWatcherLosses("station");
  hand_writer_.LogWatcherLosses("station");
  return SessionExitCode();
}

SessionSummary StationNode::Summary() const {
  HandCounts hand{.frames = pipeline_.counters().frames,
                  .hand_frames = pipeline_.counters().hand_frames};
  {
    std::lock_guard lock(shared_mutex_);
    hand.harvest_gestures = harvest_gestures_;
  }
  return core_.Summarize(hand, SteadyNowUs());
}

}  // namespace handpick::station
