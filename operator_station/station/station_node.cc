#include "operator_station/station/station_node.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "operator_station/console/console_access.h"
#include "operator_station/monitor/status_board.h"
#include "operator_station/sources/hand_source_factory.h"
#include "operator_station/sources/scripted_operator.h"
#include "shared/app/program.h"
#include "shared/dds/session_history.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "shared/logging/logging.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::station {
namespace {

using sources::SteadyNowUs;

constexpr std::int64_t kSecondUs = 1'000'000;
enum RobotWake : dds::WaitToken { kWakeStatus = 1, kWakeJoints, kWakeHarvest, kWakeFault };

// How long the robot must be idle after the source ended before the session counts as done.
constexpr std::int64_t kDoneQuietUs = 2 * kSecondUs;
// How often a start-up command the robot has not echoed yet goes again.
constexpr std::int64_t kStartCommandResendUs = 2 * kSecondUs;

}  // namespace

std::string SessionSummary::ToJson() const {
  nlohmann::json j = {
      {"fruits_total", fruits_total},
      {"fruits_picked", fruits_picked},
      {"picks_aborted", picks_aborted},
      {"mean_pick_s", mean_pick_s},
      {"time_per_fruit_s", time_per_fruit_s},
      {"latency_ms",
       {{"p50", latency_ms.p50},
        {"p99", latency_ms.p99},
        {"max", latency_ms.max},
        {"samples", latency_ms.count},
        {"method", latency_method}}},
      {"link_round_trip_ms", link_round_trip_ms},
      {"faults", faults},
      {"frames", frames},
      {"hand_frames", hand_frames},
      {"harvest_gestures", harvest_gestures},
      {"duration_s", duration_s},
      {"robot_seen", robot_seen},
      {"session_id", session_id},
  };
  return j.dump();
}

std::string SessionSummary::ToText() const {
  char text[512];
  std::snprintf(
      text, sizeof text,
      "session summary: %u of %u fruits picked (%u aborted) in %.1f s\n"
      "  time per fruit %.2f s, automatic pick %.2f s on average\n"
      "  latency hand frame -> servo goal: p50 %.3f ms, p99 %.3f ms, max %.3f ms "
      "(%zu samples, %s)\n"
      "  faults %llu, harvest gestures %llu, frames %llu (%llu with a hand)",
      fruits_picked, fruits_total, picks_aborted, duration_s, time_per_fruit_s, mean_pick_s,
      latency_ms.p50, latency_ms.p99, latency_ms.max, latency_ms.count, latency_method.c_str(),
      static_cast<unsigned long long>(faults), static_cast<unsigned long long>(harvest_gestures),
      static_cast<unsigned long long>(frames), static_cast<unsigned long long>(hand_frames));
  return text;
}

StationNode::StationNode(StationOptions options)
    : options_(std::move(options)),
      participant_(dds::MakeParticipant(options_.dds)),
      target_writer_(participant_),
      gesture_writer_(participant_),
      command_writer_(participant_),
      estop_writer_(participant_),
      hand_writer_(participant_),
      status_reader_(participant_,
                     {.robot_id = options_.config.robot_id(), .max_samples_per_take = 4}),
      joint_reader_(participant_,
                    {.robot_id = options_.config.robot_id(), .max_samples_per_take = 64}),
      harvest_reader_(participant_, {.robot_id = options_.config.robot_id()}),
      fault_reader_(participant_, {.robot_id = options_.config.robot_id()}),
      robot_waitset_(participant_),
      source_(sources::MakeHandSource(options_.config.hand())),
      pipeline_(options_.config.hand()) {
  session_id_ = dds::NewSessionId();
  robot_waitset_.AttachData(status_reader_.handle(), kWakeStatus);
  robot_waitset_.AttachData(joint_reader_.handle(), kWakeJoints);
  robot_waitset_.AttachData(harvest_reader_.handle(), kWakeHarvest);
  robot_waitset_.AttachData(fault_reader_.handle(), kWakeFault);
  if (const auto* scripted = dynamic_cast<const sources::ScriptedOperator*>(source_.get())) {
    fruits_total_ = static_cast<std::uint32_t>(scripted->fruits_mm().size());
  }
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
  auto* scripted = dynamic_cast<sources::ScriptedOperator*>(source_.get());
  hand::HandFrame frame;
  while (!hand_stop_) {
    if (!hand_started_ || source_ended_) {
      // Before the start and after the end the robot still hears the station: no hand.
      PublishHeartbeat();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (scripted != nullptr) scripted->SetWaiting(robot_busy_.load(std::memory_order_relaxed));
    const sources::SourceStatus status = source_->Next(&frame, std::chrono::milliseconds(100));
    const auto health = source_->Health();
    {
      std::lock_guard lock(shared_mutex_);
      source_state_ = std::string(sources::ToString(health.state));
    }
    if (status == sources::SourceStatus::kFrame) {
      last_source_time_us_ = frame.timestamp_us;
      PublishFrame(frame, SteadyNowUs());
    } else if (status == sources::SourceStatus::kEnd || status == sources::SourceStatus::kError) {
      if (status == sources::SourceStatus::kError) log->error("hand source: {}", health.last_error);
      source_ended_ = true;
    }
  }
  PublishHeartbeat();  // the hand is gone: tell the robot rather than leave it to the deadline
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
  handpick_TargetPose pose = dds::MakeSample<handpick_TargetPose>(options_.config.robot_id());
  pose.session_id = session_id_;
  pose.seq = ++target_seq_;
  pose.source_time_us = frame.timestamp_us;
  pose.capture_time_us = capture_wall_us;
  pose.hand_frame_id = frame.frame_id;
  pose.hand_present = output_.target.has_value();
  if (output_.target) {
    const Eigen::Vector3d& p = output_.target->position_m;
    pose.position_m = {p.x(), p.y(), p.z()};
    pose.clamped = output_.target->clamped.any();
  }
  StampTarget(capture_mono_us, &pose);
  NoteWrite(target_writer_.Write(pose));
  for (const hand::GestureEvent& event : output_.events) {
    if (event.type == hand::GestureType::kHarvestTrigger) {
      SendGesture(handpick_GESTURE_HARVEST, pose.send_time_us);
    } else if (event.type == hand::GestureType::kDoubleTap) {
      SendGesture(handpick_GESTURE_DOUBLE_TAP, pose.send_time_us);
    }
  }
  {
    std::lock_guard lock(shared_mutex_);
    hand_present_ = pose.hand_present;
    if (output_.target) last_target_m_ = output_.target->position_m;
  }
  const std::int64_t now = SteadyNowUs();
  if (now < next_hand_sample_us_) return;
  next_hand_sample_us_ = now + static_cast<std::int64_t>(1e6 / options_.hand_sample_rate_hz);
  handpick_HandFrameSample sample =
      dds::MakeSample<handpick_HandFrameSample>(options_.config.robot_id());
  sample.frame_id = frame.frame_id;
  sample.source_time_us = frame.timestamp_us;
  sample.hand_present = frame.hand.has_value();
  if (frame.hand) {
    const hand::HandState& h = *frame.hand;
    sample.palm_position_mm = {h.palm_position_mm.x(), h.palm_position_mm.y(),
                               h.palm_position_mm.z()};
    sample.palm_normal = {h.palm_normal.x(), h.palm_normal.y(), h.palm_normal.z()};
    for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
      const Eigen::Vector3d& tip = h.fingers[f].tip_position_mm;
      sample.fingertips_mm[f] = {tip.x(), tip.y(), tip.z()};
    }
    sample.grab_strength = h.grab_strength;
    sample.pinch_strength = h.pinch_strength;
  }
  NoteWrite(hand_writer_.Write(sample));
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
  handpick_TargetPose pose = dds::MakeSample<handpick_TargetPose>(options_.config.robot_id());
  pose.session_id = session_id_;
  pose.seq = ++target_seq_;
  pose.source_time_us = last_source_time_us_;  // the source's clock, so it is never "stale"
  pose.capture_time_us = dds::WallClockMicros();
  pose.hand_present = false;
  StampTarget(SteadyNowUs(), &pose);
  NoteWrite(target_writer_.Write(pose));
}

std::uint64_t StationNode::SendCommand(handpick_CommandKind kind, double value) {
  handpick_OperatorCommand command =
      dds::MakeSample<handpick_OperatorCommand>(options_.config.robot_id());
  dds::SetText(command.station_id, options_.station_id);
  command.session_id = session_id_;
  command.seq = ++command_seq_;
  command.kind = kind;
  command.speed_fraction = value;
  command.harvest_gesture = value > 0.5 ? handpick_GESTURE_PINCH : handpick_GESTURE_DOUBLE_TAP;
  WriteCommand(command);
  last_command_ = command;
  return command.seq;
}

void StationNode::WriteCommand(handpick_OperatorCommand& command) {
  command.time_us = dds::WallClockMicros();
  const bool estop = command.kind == handpick_CMD_EMERGENCY_STOP;
  const dds::Status written = (estop ? estop_writer_ : command_writer_).Write(command);
  auto log = logging::Get("station");
  if (!written.ok()) {
    log->error("command {} not sent: {}", CommandName(command.kind), written.ToString());
  } else {
    log->info("sent {} (#{})", CommandName(command.kind), command.seq);
  }
}

void StationNode::SendGesture(handpick_GestureKind kind, std::int64_t time_us) {
  handpick_GestureEvent gesture =
      dds::MakeSample<handpick_GestureEvent>(options_.config.robot_id());
  dds::SetText(gesture.station_id, options_.station_id);
  gesture.session_id = session_id_;
  gesture.seq = ++command_seq_;
  gesture.kind = kind;
  gesture.time_us = time_us;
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
    joint_state_ = state;
    joint_state_seen_ = true;
    robot_clock_.AddExchange(state.echo_station_mono_us, state.echo_receive_mono_us, state.mono_us,
                             now);
    // One latency sample per target that reached the bus, measured by the robot across the
    // two clocks (a difference of one machine's wall clock and the other's would be off by
    // their offset).
    if (state.applied_target_seq != 0 && state.applied_target_seq != last_latency_seq_ &&
        state.applied_target_latency_us >= 0) {
      last_latency_seq_ = state.applied_target_seq;
      const double latency_ms = static_cast<double>(state.applied_target_latency_us) / 1000.0;
      latency_ms_.Add(latency_ms);
      recent_latency_ms_.Add(latency_ms);
      latency_uncertainty_us_ = state.latency_uncertainty_us;
    }
  }
  if (!taken->samples.empty() && joint_state_.mono_us != 0) {
    std::lock_guard lock(shared_mutex_);
    echo_robot_mono_us_ = joint_state_.mono_us;
    echo_receive_mono_us_ = now;
  }
}

std::string StationNode::LatencyMethod() const {
  if (latency_uncertainty_us_ < 0) return "not measured: no clock exchange with the robot yet";
  char text[96];
  std::snprintf(text, sizeof text, "one-way, offset-corrected ±%.2f ms",
                static_cast<double>(latency_uncertainty_us_) / 1000.0);
  return text;
}

void StationNode::PollRobot() {
  if (const auto taken = status_reader_.Take(); taken.ok() && taken->latest()) {
    robot_status_ = *taken->latest();
    robot_seen_ = true;
  }
  TakeJointStates();
  if (const auto taken = harvest_reader_.Take(); taken.ok()) {
    for (const handpick_HarvestEvent& event : taken->samples) {
      if (event.session_id != session_id_) continue;  // history of other sessions
      if (event.outcome == handpick_OUTCOME_COMPLETED) {
        ++picks_completed_;
        pick_s_.Add(static_cast<double>(event.duration_us) / 1e6);
      } else if (event.outcome != handpick_OUTCOME_STARTED) {
        ++picks_aborted_;
      }
      logging::Get("station.robot")->info("{}", dds::TextOf(event.reason));
    }
  }
  if (const auto taken = fault_reader_.Take(); taken.ok()) {
    for (const handpick_Fault& fault : taken->samples) {
      if (fault.session_id != session_id_) continue;
      if (fault.severity >= handpick_SEVERITY_ERROR) ++faults_;
      auto log = logging::Get("station.robot");
      log->log(fault.severity >= handpick_SEVERITY_ERROR ? spdlog::level::err : spdlog::level::warn,
               "robot fault: {}", dds::TextOf(fault.text));
    }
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
  console_options.access = access.policy;
  console_options.tls = access.tls;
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
  for (const std::string& url : urls) std::fprintf(stderr, "console: open %s\n", url.c_str());
  if (!access.fingerprint.empty()) {
    std::fprintf(stderr,
                 "console: its TLS certificate is %s; accept it in the browser only if the "
                 "browser shows the same fingerprint\n",
                 access.fingerprint.c_str());
  }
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
  console_inbox_.Drain([this](const QueuedCommand& c) { SendCommand(c.kind, c.value); });
}

// Its status and joints arrived, and its command reader is matched: a command written before
// that match would reach no one.
bool StationNode::RobotSeen() const {
  const auto matched = command_writer_.Matched();
  return robot_seen_ && joint_state_seen_ && matched.ok() && matched->current_count > 0;
}

// The robot applied the ready command (its status echoes this session and the command's seq)
// and its arm has stopped moving: status is published on every change, so this cannot be an
// old sample.
bool StationNode::RobotReadyAndSettled() const {
  return robot_status_.mode == handpick_MODE_PICKING_READY && Applied(ready_command_seq_) &&
         !robot_status_.arm_moving;
}

// Whether the robot's status says it applied this session's command `seq` (a seq of an earlier
// session, this station's before a restart, says nothing about this one's).
bool StationNode::Applied(std::uint64_t seq) const {
  return robot_status_.last_command_session_id == session_id_ &&
         robot_status_.last_command_seq >= seq;
}

bool StationNode::RobotTracking() const {
  return robot_status_.tracking_on && Applied(last_command_.seq);
}

bool StationNode::WaitFor(const std::atomic<bool>& stop, double timeout_s, const char* what,
                          bool (StationNode::*ready)() const, bool resend_last_command) {
  const std::int64_t deadline = SteadyNowUs() + static_cast<std::int64_t>(timeout_s * 1e6);
  std::int64_t next_resend = SteadyNowUs() + kStartCommandResendUs;
  while (!stop && SteadyNowUs() < deadline) {
    DrainConsoleCommands();  // an e-stop from the console must not wait for the start-up
    WaitForRobot(std::chrono::milliseconds(20));
    if ((this->*ready)()) return true;
    // A reader that matched the command writer after a write never gets that sample (volatile),
    // and over a lossy link discovery can take seconds: the same command (same seq, which the
    // robot applies once) goes again until the robot's status echoes it.
    if (resend_last_command && !Applied(last_command_.seq) && SteadyNowUs() >= next_resend) {
      WriteCommand(last_command_);
      next_resend = SteadyNowUs() + kStartCommandResendUs;
    }
  }
  if (!stop) logging::Get("station")->error("gave up waiting {:.0f} s for {}", timeout_s, what);
  return false;
}

bool StationNode::AutoStart(const std::atomic<bool>& stop) {
  auto log = logging::Get("station");
  log->info("waiting for robot '{}' on domain {}", options_.config.robot_id(),
            options_.dds.domain_id);
  if (!WaitFor(stop, 30,
               "the robot (is robot_server running with the same --domain and --robot-id?)",
               &StationNode::RobotSeen)) {
    return false;
  }
  ready_command_seq_ = SendCommand(handpick_CMD_PICKING_READY_MODE, 0);
  if (!WaitFor(stop, 30, "the arm to reach the picking-ready pose",
               &StationNode::RobotReadyAndSettled, /*resend_last_command=*/true)) {
    return false;
  }
  SendCommand(handpick_CMD_TRACKING_ON, 0);
  return WaitFor(stop, 10, "tracking to be switched on", &StationNode::RobotTracking,
                 /*resend_last_command=*/true);
}

bool StationNode::WorkDone() const {
  return source_ended_ && idle_since_us_ != 0 && SteadyNowUs() - idle_since_us_ >= kDoneQuietUs;
}

void StationNode::HandleKey(char key) {
  if (key == 's') {
    const double next = robot_status_.speed_fraction < 0.45  ? 0.6
                        : robot_status_.speed_fraction < 0.9 ? 1.0
                                                             : 0.3;
    SendCommand(handpick_CMD_SET_SPEED, next);
    return;
  }
  if (key == 'g') {
    SendCommand(handpick_CMD_SET_HARVEST_GESTURE,
                robot_status_.harvest_gesture == handpick_GESTURE_PINCH ? 0.0 : 1.0);
    return;
  }
  if (const auto kind = CommandByKey(key, robot_status_.tracking_on)) SendCommand(*kind, 0);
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
  const stats::Summary latency = recent_latency_ms_.Summarize();
  const std::string mode =
      robot_seen_ ? monitor::DisplayName(wire::RobotModeName(robot_status_.mode)) : "not seen";
  const std::string phase =
      monitor::DisplayName(wire::HarvestPhaseName(robot_status_.harvest_phase));
  const std::string link = monitor::DisplayName(wire::LinkStateName(robot_status_.operator_link));
  const std::int64_t round_trip_us = std::max<std::int64_t>(robot_clock_.latest_round_trip_us(), 0);
  char line[360];
  std::snprintf(line, sizeof line,
                "src %-9s hand %-3s target %+.3f %+.3f %+.3f m | robot %s%s %s/%s link %s rtt "
                "%.1f ms | picked %u | latency (last 512) p50 %.2f ms p99 %.2f ms ±%.2f",
                source_state.c_str(), hand ? "yes" : "no", target.x(), target.y(), target.z(),
                mode.c_str(), robot_status_.estop_latched ? " E-STOP" : "", phase.c_str(),
                robot_status_.tracking_on ? "tracking" : "-", link.c_str(),
                static_cast<double>(round_trip_us) / 1000.0, robot_status_.fruit_count, latency.p50,
                latency.p99, static_cast<double>(latency_uncertainty_us_) / 1000.0);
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

int StationNode::Run(const std::atomic<bool>& stop) {
  start_us_ = SteadyNowUs();
  hand_thread_ = std::thread(&StationNode::HandLoop, this);
  if (options_.auto_start && !AutoStart(stop)) {
    hand_stop_ = true;
    return stop ? app::kExitOk : app::kExitFailure;
  }
  tracking_since_us_ = SteadyNowUs();
  hand_started_ = true;
  RawTerminal terminal(options_.interactive);
  if (options_.interactive) std::fprintf(stderr, "%s\n", KeyHelp().c_str());
  const std::int64_t status_period = options_.interactive ? 100'000 : 5 * kSecondUs;
  std::int64_t next_status = 0;
  const std::int64_t script_start = SteadyNowUs();
  while (!stop) {
    DrainConsoleCommands();
    WaitForRobot(std::chrono::milliseconds(20));  // a key waits at most this long too
    const std::int64_t now = SteadyNowUs();
    while (next_script_item_ < options_.script.size() &&
           now - script_start >= options_.script[next_script_item_].at_s * 1e6) {
      const TimedCommand& item = options_.script[next_script_item_++];
      SendCommand(item.kind, item.value);
    }
    const bool harvesting = robot_status_.mode == handpick_MODE_HARVESTING;
    robot_busy_.store(harvesting, std::memory_order_relaxed);
    idle_since_us_ = (!source_ended_ || harvesting) ? 0 : (idle_since_us_ ? idle_since_us_ : now);
    if (options_.exit_when_done && WorkDone()) break;
    if (options_.duration_s > 0 && now - start_us_ >= options_.duration_s * 1e6) break;
    if (now >= next_status) {
      ShowStatus(false);
      next_status = now + status_period;
    }
    const char key = terminal.ReadKey(0);
    if (key == 'q') break;
    if (key != 0) HandleKey(key);
  }
  hand_stop_ = true;
  if (hand_thread_.joinable()) hand_thread_.join();
  PollRobot();
  if (options_.interactive) std::fprintf(stderr, "\n");
  ShowStatus(true);
  LogConsoleCounters();
  return app::kExitOk;
}

SessionSummary StationNode::Summary() const {
  SessionSummary s;
  s.frames = pipeline_.counters().frames;
  s.hand_frames = pipeline_.counters().hand_frames;
  {
    std::lock_guard lock(shared_mutex_);
    s.harvest_gestures = harvest_gestures_;
  }
  s.fruits_total =
      fruits_total_ != 0 ? fruits_total_ : static_cast<std::uint32_t>(s.harvest_gestures);
  s.fruits_picked = picks_completed_;
  s.picks_aborted = picks_aborted_;
  s.mean_pick_s = pick_s_.Summarize().mean;
  s.duration_s = static_cast<double>(SteadyNowUs() - start_us_) / 1e6;
  const double tracked_s = static_cast<double>(SteadyNowUs() - tracking_since_us_) / 1e6;
  s.time_per_fruit_s = picks_completed_ > 0 ? tracked_s / picks_completed_ : 0;
  s.latency_ms = latency_ms_.Summarize();
  s.latency_method = LatencyMethod();
  const dds::LinkEstimate link = robot_clock_.Estimate(SteadyNowUs());
  s.link_round_trip_ms = link.valid ? static_cast<double>(link.round_trip_us) / 1000.0 : -1;
  s.faults = faults_;
  s.robot_seen = robot_seen_;
  s.session_id = session_id_;
  return s;
}

}  // namespace handpick::station
