// The station's session logic, free of middleware, terminal and threads: the auto-start
// (wait for the robot, picking-ready, tracking on, each start-up command resent until the
// robot echoes it), the command script, done detection, and the summary and latency figures.
// station_node feeds it the robot's samples as taken and the time; its commands go out
// through a CommandSink. Nothing here reads a clock, and nothing on the per-cycle path
// allocates or throws.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "operator_station/station/operator_commands.h"
#include "operator_station/station/session_summary.h"
#include "operator_station/station/station_wire.h"
#include "shared/dds/link_clock.h"
#include "shared/stats/sample_stats.h"

namespace handpick::station {

// How often a start-up command the robot has not echoed yet goes again.
inline constexpr std::int64_t kStartCommandResendUs = 2'000'000;
// How long the robot must be idle after the source ended before the session counts as done.
inline constexpr std::int64_t kDoneQuietUs = 2'000'000;

struct StationCoreOptions {
  std::string robot_id;
  std::string station_id;
  std::uint64_t session_id = 0;      // this station run's, never 0
  std::string operator_name;         // sent with gestures and commands; may be empty
  std::vector<TimedCommand> script;  // timed commands, from the start of the session
  bool auto_start = false;           // picking-ready + tracking on before the session
  bool exit_when_done = false;       // done when the source ended and the robot is idle again
  double duration_s = 0;             // done after this long; 0 = no limit
  std::uint32_t fruits_to_pick = 0;  // the source's plan; 0 = count the harvest gestures
};

struct StartupStep;  // one step of the auto-start (station_core.cc)

// Where the core's commands go: the DDS writers in the station, a recorder in tests.
class CommandSink {
 public:
  virtual ~CommandSink() = default;
  // Stamps command.time_us and writes it; called again with the same seq for a resend.
  virtual void Write(handpick_OperatorCommand& command) = 0;
};

enum class SessionPhase : std::uint8_t {
  kWaitingForRobot,     // auto-start: until its status, its joints and its command reader
  kWaitingForReady,     // auto-start: picking-ready sent, until the arm settled there
  kWaitingForTracking,  // auto-start: tracking-on sent, until the status echoes it
  kRunning,             // the hand drives the robot, the script runs
  kDone,                // the work is done or the duration is over
  kGaveUp,              // a start-up step timed out (StartupWaitTimeoutS, StartupWaitWhat)
};

// What the station knows besides the robot's samples, at each tick.
struct StationTick {
  std::int64_t now_us = 0;
  bool source_ended = false;
  // The robot's command reader matched this station's writer: a command written before that
  // reaches no one. Only read while waiting for the robot.
  bool command_reader_matched = false;
};

// The hand side's counts for the summary (the hand thread's, not the core's).
struct HandCounts {
  std::uint64_t frames = 0;
  std::uint64_t hand_frames = 0;
  std::uint64_t harvest_gestures = 0;
};

class StationCore {
 public:
  StationCore(StationCoreOptions options, CommandSink& sink);

  // The session starts: the start-up steps with auto_start, otherwise running at once.
  void Start(std::int64_t now_us);

  // The robot's samples as taken; a harvest event or fault of another session (history of an
  // earlier station run) is ignored and returns false.
  void OnStatus(const handpick_RobotStatus& status);
  void OnJointState(const handpick_JointState& state, std::int64_t now_us);
  bool OnHarvestEvent(const handpick_HarvestEvent& event);
  bool OnFault(const handpick_Fault& fault);

  // One pass of the station's loop, after the robot's samples were taken: start-up progress
  // and resends, due script commands, done detection.
  SessionPhase Tick(const StationTick& tick);

  // Sends an operator command (key, console, script, start-up) at once; returns its seq.
  std::uint64_t SendCommand(handpick_CommandKind kind, double value);
  // The next number of the session's sequence, which commands and gestures share (the robot
  // gates both on it). The one member safe to call from another thread (the hand's).
  std::uint64_t NextSeq() { return seq_.fetch_add(1, std::memory_order_relaxed) + 1; }

  SessionSummary Summarize(const HandCounts& hand, std::int64_t now_us) const;

  SessionPhase phase() const { return phase_; }
  bool starting() const;
  // The robot is picking: a closed-loop hand source waits (HandSourceInterface::SetRobotBusy).
  bool robot_busy() const { return robot_busy_; }
  // The robot's arm is still moving (HandSourceInterface::SetArmMoving).
  bool arm_moving() const { return robot_status_.arm_moving; }
  // The start-up step waited for and how long it was given (its limit, or less when
  // duration_s ends the run first), for the message when it gave up.
  const char* StartupWaitWhat() const;
  double StartupWaitTimeoutS() const;
  bool StartupCutByDuration() const { return startup_cut_by_duration_; }
  // Why the session's work counts as not done, for exit_when_done's exit code: the robot was
  // never seen, or no fruit was picked; "" when it was done.
  std::string WorkNotDone() const;

  const StationIdentity& identity() const { return identity_; }
  const handpick_RobotStatus& robot_status() const { return robot_status_; }
  bool robot_seen() const { return robot_seen_; }
  const handpick_JointState& joint_state() const { return joint_state_; }
  const dds::LinkClock& robot_clock() const { return robot_clock_; }
  stats::Summary RecentLatencyMs() const { return recent_latency_ms_.Summarize(); }
  std::int64_t latency_uncertainty_us() const { return latency_uncertainty_us_; }

 private:
  void EnterStartupStep(SessionPhase phase, std::int64_t now_us);
  void StepStartup(const StationTick& tick);
  bool StartupStepReached(const StationTick& tick) const;
  void FinishStartupStep(std::int64_t now_us);
  void BeginSession(std::int64_t now_us);
  void StepSession(const StationTick& tick);
  bool WorkDone(const StationTick& tick) const;
  bool Applied(std::uint64_t seq) const;
  std::string LatencyMethod() const;

  StationCoreOptions options_;
  StationIdentity identity_;  // views into options_
  CommandSink& sink_;
  std::atomic<std::uint64_t> seq_{0};
  SessionPhase phase_ = SessionPhase::kWaitingForRobot;
  const StartupStep* startup_step_ = nullptr;  // the one waited for, or that timed out
  std::int64_t step_deadline_us_ = 0;
  double step_wait_s_ = 0;
  bool startup_cut_by_duration_ = false;
  std::int64_t next_resend_us_ = 0;

  handpick_RobotStatus robot_status_{};
  handpick_JointState joint_state_{};
  bool robot_seen_ = false;
  bool joint_state_seen_ = false;
  bool robot_busy_ = false;
  std::uint64_t ready_command_seq_ = 0;
  handpick_OperatorCommand last_command_{};  // the last one sent, for a start-up resend

  std::int64_t start_us_ = 0;
  std::int64_t tracking_since_us_ = 0;
  std::optional<std::int64_t> idle_since_us_;  // source ended and robot not picking since
  std::size_t next_script_item_ = 0;

  std::uint64_t last_latency_seq_ = 0;
  std::int64_t latency_uncertainty_us_ = -1;  // of the newest latency sample
  dds::LinkClock robot_clock_;  // this machine's view of the robot's clock, for the round trip
  stats::SampleStats latency_ms_{1 << 18};       // the whole session, for the summary
  stats::RecentSamples recent_latency_ms_{512};  // the status line
  stats::SampleStats pick_s_{4096};
  std::uint32_t picks_completed_ = 0;
  std::uint32_t picks_aborted_ = 0;
  std::uint64_t faults_ = 0;
};

}  // namespace handpick::station
