// operator_station's node: the hand pipeline on the configured source, publishing targets at
// the frame rate and gestures as they happen, commands from the terminal or a script, and a
// live view of the robot. The hand runs on its own thread so the terminal never delays it.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "handpick/config/operator.pb.h"
#include "handpick_operator.h"
#include "handpick_robot.h"
#include "operator_station/console/console_command.h"
#include "operator_station/console/console_options.h"
#include "operator_station/console/console_service.h"
#include "operator_station/sources/hand_source_interface.h"
#include "operator_station/station/console_command_inbox.h"
#include "operator_station/station/operator_commands.h"
#include "operator_station/station/session_summary.h"
#include "operator_station/station/station_core.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/watched_writer.h"
#include "shared/dds/writer.h"
#include "shared/hand/hand_pipeline.h"
#include "shared/web/access_setup.h"
#include "shared/wire/sample_check.h"

namespace handpick::station {

struct StationOptions {
  config::OperatorConfig config;
  dds::DdsFlags dds;
  std::string station_id;            // names this station in commands
  std::vector<TimedCommand> script;  // timed commands for unattended sessions
  bool auto_start = false;           // picking-ready + tracking on before the hand starts
  bool exit_when_done = false;       // stop when the source ended and the robot is idle again
  double duration_s = 0;             // stop after this long; 0 = no limit
  bool interactive = false;          // keys from the terminal, live status line
  double hand_sample_rate_hz = 30;   // HandFrameSample publication for monitors
  // The browser console (0 = off). A busy default port only turns it off with a warning; a
  // port asked for explicitly (console_port_explicit) that cannot be bound is an error.
  std::uint16_t console_port = console::kDefaultConsolePort;
  bool console_port_explicit = false;
  std::string console_bind = "127.0.0.1";  // 0.0.0.0 for phones and laptops on the LAN
};

// The DDS wiring, the hand thread and the terminal around the session logic of StationCore.
class StationNode final : private CommandSink {
 public:
  explicit StationNode(StationOptions options);
  ~StationNode() override;

  // Runs until `stop`, the duration, or (with exit_when_done) the end of the work.
  int Run(const std::atomic<bool>& stop);
  SessionSummary Summary() const;

 private:
  void HandLoop();
  // Records a change of the source's state for the status line and the console.
  void NoteSourceState(sources::SourceState state);
  void PublishFrame(const hand::HandFrame& frame, std::int64_t capture_mono_us);
  void PublishHandSample(const hand::HandFrame& frame);
  void PublishHeartbeat();
  // Counts a failed best-effort write; logs the first and every thousandth.
  void NoteWrite(const dds::Status& written);
  // CommandSink: stamps the send time and writes (again, when resent) on the e-stop's or the
  // commands' writer.
  void Write(handpick_OperatorCommand& command) override;
  // One write of a command; false (logged the first time) when the writer stayed full.
  bool SendNow(const handpick_OperatorCommand& command, bool retry);
  void HoldUnsent(const handpick_OperatorCommand& command);
  void RetryUnsent();
  void SendGesture(handpick_GestureKind kind, std::int64_t time_us);
  // Fills the monotonic stamps and the echo of a target about to be written.
  void StampTarget(std::int64_t capture_mono_us, handpick_TargetPose* pose);

  // One pass of the main thread: the console's commands, the robot's samples, the core's
  // decisions; returns the time the core ticked at.
  std::int64_t Cycle();
  // The auto-start: true once tracking is on; false when it gave up or `stop` came first.
  bool AutoStart(const std::atomic<bool>& stop);
  // The session proper, with the terminal's keys and status line, until stop, 'q' or done.
  void RunSession(const std::atomic<bool>& stop);
  // Every kNoRobotHintUs while no status of the robot came: what to check (same domain,
  // profile and robot id on both machines).
  void HintWhileNoRobot(std::int64_t now_us);
  // The exit code of a session that ran: with exit_when_done, 1 when its work was not done.
  int SessionExitCode() const;
  // Waits up to `timeout` for the robot's samples, then takes them (PollRobot): taking them on
  // arrival keeps the echo stamps exact.
  void WaitForRobot(std::chrono::milliseconds timeout);
  void PollRobot();
  void TakeJointStates();
  void ReportRefusedSamples(std::int64_t now_us);
  bool CommandReaderMatched() const;
  void HandleKey(char key);
  void ShowStatus(bool final_line);

  // Starts the browser console when a port is set (start-up; throws on an explicit busy port).
  void StartConsole();
  void OnConsoleStartFailed(const std::string& why);
  // Logs where to open the console (URLs with the token, the certificate's fingerprint) and
  // writes the URL to the state folder's console-url.
  void AnnounceConsole(const web::PreparedAccess& access);
  // A page's command, on the web server's thread: checked by name and queued, never sent here.
  console::CommandReply OnConsoleCommand(const console::ConsoleCommand& command);
  // Sends the console's queued commands (main thread).
  void DrainConsoleCommands();
  void LogConsoleCounters() const;

  StationOptions options_;
  dds::Participant participant_;
  dds::WatchedWriter<handpick_TargetPose> target_writer_;
  dds::Writer<handpick_GestureEvent> gesture_writer_;
  dds::Writer<handpick_OperatorCommand> command_writer_;
  // The emergency stop's own writer: reliable delivery is in order per writer, so on a lossy
  // link a stop sent here never waits behind the retransmission of an earlier command.
  dds::Writer<handpick_OperatorCommand> estop_writer_;
  dds::WatchedWriter<handpick_HandFrameSample> hand_writer_;
  dds::Reader<handpick_RobotStatus> status_reader_;
  dds::Reader<handpick_JointState> joint_reader_;
  dds::Reader<handpick_HarvestEvent> harvest_reader_;
  dds::Reader<handpick_Fault> fault_reader_;
  dds::WaitSet robot_waitset_;  // wakes the main thread when the robot published

  std::unique_ptr<sources::HandSourceInterface> source_;
  // The session logic; the main thread's, except NextSeq() and identity() (fixed at start).
  StationCore core_;
  wire::RefusedSamples refused_;  // robot samples dropped as impossible (PollRobot's thread)
  // Commands whose write timed out (the reliable writer stayed full past its blocking time on
  // a lossy link), in order, retried each cycle before any later one: the robot's sequence
  // gate refuses a number below one it applied, so a later command must not overtake them.
  static constexpr std::size_t kUnsentCapacity = 64;
  std::array<handpick_OperatorCommand, kUnsentCapacity> unsent_{};
  std::size_t unsent_count_ = 0;
  hand::HandPipeline pipeline_;
  hand::HandPipelineOutput output_;
  std::thread hand_thread_;
  std::atomic<bool> hand_started_{false};
  std::atomic<bool> hand_stop_{false};
  std::atomic<bool> source_ended_{false};
  std::atomic<std::uint64_t> write_failures_{0};
  std::uint64_t target_seq_ = 0;
  std::int64_t last_source_time_us_ = 0;  // hand thread only
  // What the robot is doing, from core_, for the scripted source on the hand thread: one value,
  // so the hand thread never sees half of an update.
  struct RobotActivity {
    bool busy = false;        // core_.robot_busy()
    bool arm_moving = false;  // core_.arm_moving()
  };
  std::atomic<RobotActivity> robot_activity_{RobotActivity{}};
  static_assert(std::atomic<RobotActivity>::is_always_lock_free);
  std::int64_t next_hand_sample_us_ = 0;
  std::int64_t next_robot_hint_us_ = 0;  // 0 until the first cycle: first hint one period on

  // Shared between the hand thread and the main thread.
  mutable std::mutex shared_mutex_;
  std::string source_state_ = "starting";
  sources::SourceState last_source_state_ = sources::SourceState::kStarting;  // hand thread only
  // The newest joint state's robot stamp and when it was taken here: echoed in every target so
  // the robot can relate this machine's clock to its own (dds::LinkClock).
  std::int64_t echo_robot_mono_us_ = 0;
  std::int64_t echo_receive_mono_us_ = 0;
  bool hand_present_ = false;
  Eigen::Vector3d last_target_m_ = Eigen::Vector3d::Zero();
  std::uint64_t harvest_gestures_ = 0;

  // The browser console: its own thread and DDS readers; last, so it stops first.
  ConsoleCommandInbox console_inbox_;
  std::unique_ptr<console::ConsoleService> console_;
};

}  // namespace handpick::station
