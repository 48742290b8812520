// robot_server's node: the robot controller wired to Cyclone DDS and to the hardware. One
// thread runs a fixed-rate control loop that also wakes when a target, command or gesture
// arrives, so a new target reaches the servo bus without waiting for the next period.
// DDS takes never block; every write is keep-last or bounded.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "handpick/config/robot.pb.h"
#include "handpick_operator.h"
#include "handpick_robot.h"
#include "robot_server/core/robot_controller.h"
#include "robot_server/hardware/joint_bus_interface.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_interface.h"
#include "robot_server/server/journal_writer.h"
#include "robot_server/server/operator_link_timing.h"
#include "robot_server/server/pick_journal.h"
#include "shared/app/state_directory.h"
#include "shared/app/systemd_notify.h"
#include "shared/dds/dds_flags.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/dds/sequence_gate.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/watched_writer.h"
#include "shared/dds/writer.h"
#include "shared/harvest_log/harvest_log_builder.h"
#include "shared/harvest_log/harvest_log_writer.h"
#include "shared/logging/logging.h"

namespace handpick::robot {

struct RobotNodeOptions {
  config::RobotConfig config;
  dds::DdsFlags dds;
  double run_seconds = 0;  // stop after this long; 0 = until asked to stop
  // Where the pick journal and the harvest log (harvest-log-ROBOT.sqlite) live.
  std::filesystem::path state_dir = app::DefaultStateDirectory();
  harvest_log::Retention harvest_log_retention;
  bool keep_harvest_log = true;  // false: none (to measure its cost, or a read-only disk)
};

class RobotNode {
 public:
  // Start-up: DDS entities, hardware bring-up (configure, torque on), the controller at the
  // servos' actual positions, and the report of a pick the last run left unfinished (the arm
  // then holds in safe stop until a fault reset). Throws with what failed and what to do.
  explicit RobotNode(const RobotNodeOptions& options);
  ~RobotNode();

  // Runs until `stop` is set or run_seconds pass. Returns a handpick exit code.
  int Run(const std::atomic<bool>& stop);

 private:
  void BringUpHardware();
  // One bring-up of the servo bus: configure, agreed positions, torque on holding them. The
  // measured joints, or empty with `failure` saying which step failed.
  std::optional<JointVector> TryBringUpBus(std::string* failure);
  // Reads the journal of the last run; reports and holds when it stopped mid-pick.
  void ReportInterruptedPick(std::int64_t now_us);
  void PublishInterruptedPick(const PickRecord& record, JournalRead read);
  // Posts the pick's phase to record to the journal writer when it changed (never blocks).
  void JournalPick();
  // Lets the pick's pending phase take effect once the journal holds it (write-ahead: a kill
  // at any instant finds the journal at, or one ahead of, the phase the arm is in).
  void ActOnJournaledPhase(std::int64_t now_us);
  void Cycle(std::int64_t now_us, bool periodic);
  void TakeTargets(std::int64_t now_us);
  void TakeCommands(std::int64_t now_us);
  void TakeGestures(std::int64_t now_us);
  // Wire version and plausible stamps; logs (throttled) and false otherwise.
  bool Admissible(const handpick_OperatorCommand& command);
  void ApplyEmergencyStop(const handpick_OperatorCommand& command, std::int64_t now_us);
  void NoteApplied(std::uint64_t session_id, std::uint64_t seq);
  void NoteOperator(const char* station_id, const char* operator_name);
  // Counts and logs (throttled) a command or gesture whose stamp no real station produces.
  void RefuseImplausible(const char* what, std::uint64_t session_id, std::uint64_t seq,
                         std::int64_t time_us);
  void LogGateRefusal(const char* what, std::uint64_t seq, std::string_view station_id,
                      const dds::GateDecision& gate);
  void ReadServos(std::int64_t now_us);
  void WriteActuators(const ControlOutput& output, std::int64_t now_us);
  void Publish(std::int64_t now_us, bool periodic);
  void PublishStatus(std::int64_t now_us);
  void PublishEvents();
  // Publishes a sample and logs it in the harvest log: the log is what the robot said.
  template <typename AnyWriter, typename Sample>
  void Send(AnyWriter& writer, const Sample& sample);
  // Counts a failed DDS write and logs it at most once a second.
  void NoteWrite(const dds::Status& written);

  RobotNodeOptions options_;
  dds::Participant participant_;
  dds::Reader<handpick_TargetPose> targets_;
  dds::Reader<handpick_OperatorCommand> commands_;
  dds::Reader<handpick_GestureEvent> gestures_;
  dds::WatchedWriter<handpick_JointState> joint_state_writer_;
  dds::Writer<handpick_RobotStatus> status_writer_;
  dds::Writer<handpick_HarvestEvent> harvest_writer_;
  dds::Writer<handpick_Fault> fault_writer_;
  dds::WaitSet waitset_;
  dds::SequenceGate command_gate_;
  dds::SequenceGate gesture_gate_;

  std::unique_ptr<hardware::JointBusInterface> bus_;
  std::unique_ptr<hardware::ToolDriversInterface> tools_;
  RobotController controller_;
  PickJournal journal_;
  JournalWriter journal_writer_;
  std::unique_ptr<harvest_log::HarvestLogWriter> harvest_log_writer_;  // null: no log kept
  harvest_log::DiscardingRowSink no_harvest_log_;
  harvest_log::HarvestLogBuilder harvest_log_;
  PickRecord journaled_;  // the newest record handed (or to hand) to the writer
  bool journal_post_pending_ = false;
  bool interrupted_pick_held_ = false;  // reported after a restart, not yet fault-reset

  hardware::JointFeedbacks feedback_{};
  ControlOutput last_output_;
  handpick_JointState joint_state_{};
  handpick_RobotStatus status_{};
  handpick_Fault fault_{};
  handpick_HarvestEvent harvest_{};
  handpick_GestureKind harvest_gesture_ = handpick_GESTURE_DOUBLE_TAP;
  std::uint64_t last_command_seq_ = 0;  // of last_command_session_id_
  std::uint64_t last_command_session_id_ = 0;
  std::uint64_t fault_seq_ = 0;
  std::uint64_t joint_state_seq_ = 0;
  std::uint64_t status_seq_ = 0;
  // The newest accepted target and when its frame was captured, until its goal is written.
  std::uint64_t pending_target_seq_ = 0;
  std::int64_t pending_capture_time_us_ = 0;
  std::int64_t pending_capture_mono_us_ = 0;
  std::uint64_t applied_target_seq_ = 0;
  std::int64_t applied_capture_time_us_ = 0;
  std::int64_t applied_capture_mono_us_ = 0;
  std::int64_t goal_write_time_us_ = 0;
  std::int64_t goal_write_mono_us_ = 0;
  OperatorLinkTiming link_timing_{dds::MonotonicMicros()};
  // The station session the robot serves (its newest admitted sample's); stamped on harvest
  // events and faults so a station counts its own by identity, never by comparing clocks.
  std::uint64_t served_session_id_ = 0;
  // The newest emergency stop applied, so a redelivered one is not logged again.
  std::uint64_t last_estop_session_id_ = 0;
  std::uint64_t last_estop_seq_ = 0;
  std::int64_t last_cycle_us_ = 0;
  std::int64_t next_joint_state_us_ = 0;
  std::int64_t next_status_us_ = 0;
  std::uint64_t bus_failures_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t write_failures_ = 0;
  std::uint64_t commands_refused_ = 0;  // implausible commands and gestures
  logging::LogThrottle refusal_log_{std::chrono::seconds(1)};
  app::SystemdNotifier systemd_ = app::SystemdNotifier::FromEnvironment();  // off outside systemd
  logging::LogThrottle write_log_throttle_{std::chrono::seconds(1)};
};

}  // namespace handpick::robot
