// The robot's whole control logic, free of middleware and devices: intake of targets and
// commands, IK with the four-step selection, modes (seed §2.8.2), the one-button pick, the
// safety supervisor and the motion limiter. robot_server feeds it DDS samples and servo
// feedback and sends its output to the hardware, once per control cycle.
// Nothing here allocates, blocks or throws after construction.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "handpick/config/robot.pb.h"
#include "robot_server/core/controller_events.h"
#include "robot_server/core/feedback_monitor.h"
#include "robot_server/core/harvest_sequencer.h"
#include "robot_server/core/joint_self_check.h"
#include "robot_server/core/motion_limiter.h"
#include "robot_server/core/safety_supervisor.h"
#include "robot_server/core/target_validator.h"
#include "robot_server/hardware/joint_bus_interface.h"
#include "shared/kinematics/inverse_kinematics.h"

namespace handpick::robot {

enum class RobotMode : std::uint8_t {
  kIdle,           // holding where the arm is, waiting for a mode command (start-up, after reset)
  kZero,           // the arm straight up (harvest.zero_pose): standby and communication test
  kPickingReady,   // at the ready point; follows the hand while tracking is on
  kFruitDropping,  // over the basket
  kPicking,        // the automatic pick runs; only e-stop interrupts it
  kSafeStop,       // a servo fault stopped the arm; needs a fault reset
  kEmergencyStop,  // e-stop latched; needs a fault reset
};
std::string_view RobotModeName(RobotMode mode);

enum class CommandKind : std::uint8_t {
  kZeroMode,
  kPickingReadyMode,
  kDropMode,
  kTrackingOn,
  kTrackingOff,
  kPick,
  kSetSpeed,
  kEmergencyStop,
  kFaultReset,
  kReArm,
  kSelfCheck,
  kConfirmYes,  // answers the self-check's question about a motion
  kConfirmNo,
};
std::string_view CommandKindName(CommandKind kind);

struct CommandResult {
  bool applied = false;
  std::string_view reason;  // why it was refused; empty when applied
};

enum class CheckResult : std::uint8_t { kNotRun, kRunning, kPass, kFail };
CheckResult CheckResultOf(JointCheckVerdict verdict);

// The seed's self-check items (§2.8.3).
struct SelfCheck {
  CheckResult communication = CheckResult::kNotRun;  // every servo answers, none faulted
  CheckResult hand_source = CheckResult::kNotRun;    // operator samples arrive
  CheckResult workspace = CheckResult::kNotRun;      // every workspace corner is reachable
  CheckResult joint_motion = CheckResult::kNotRun;   // every joint passed the active check
  std::array<JointCheckResult, kinematics::kJointCount> joints{};  // the active check's
  std::int64_t time_us = 0;
};

struct ControllerStatus {
  RobotMode mode = RobotMode::kIdle;
  HarvestPhase phase = HarvestPhase::kIdle;            // in effect
  HarvestPhase phase_to_record = HarvestPhase::kIdle;  // awaiting the journal, else == phase
  bool tracking = false;
  bool has_target = false;
  bool arm_moving = false;  // the setpoint stream is still moving
  SafetyDecision safety;
  std::uint32_t pick_number = 0;  // of the running or last pick, 1-based since start
  std::uint32_t fruits_picked = 0;
  std::uint32_t picks_aborted = 0;
  double last_pick_duration_s = 0;
  std::int64_t last_pick_time_us = 0;
  double speed_scale = 0;
  std::uint64_t last_target_sequence = 0;
  std::int64_t last_target_source_time_us = 0;
  FaultCode last_fault = FaultCode::kNone;
  std::uint64_t targets_rejected = 0;
  std::uint64_t targets_late = 0;  // of those, older than safety.max_target_age_ms
  SelfCheck self_check;
};

struct ControlOutput {
  JointVector setpoint = JointVector::Zero();     // joint goals for the bus, radians
  JointVector speed_rad_s = JointVector::Zero();  // |velocity| of the setpoint stream
  ToolCommand tools;
};

class RobotController {
 public:
  // Throws config::ConfigError at start-up when the ready point or workspace is unreachable.
  RobotController(const config::RobotConfig& config, std::uint32_t wire_version);

  // Starts from the joints the servos report and holds there: never a jump at start-up.
  void Start(const JointVector& measured, std::int64_t now_us);
  // Takes in one target; an accepted one becomes the tracking goal when tracking may follow.
  TargetVerdict OnTarget(const TargetSample& sample, std::int64_t now_us);
  CommandResult OnCommand(CommandKind kind, double value, std::int64_t now_us);
  // The harvest gesture arrived: the same as a pick command. A pick starts once the arm has
  // come to rest at the hand's target (within 3 s), so it cuts where the operator pointed.
  CommandResult OnHarvestGesture(std::int64_t now_us);
  // Servo feedback of this cycle: stops the arm on faults, feeds the self-check.
  void OnFeedback(const hardware::JointFeedbacks& feedback, std::int64_t now_us);
  // A tool driver failed: the arm stops like on a servo fault.
  void OnToolFault(std::string_view what, std::int64_t now_us);
  // The last run stopped during a pick (the caller reports it): hold in safe stop, cutter off,
  // gripper at rest, until a fault reset.
  void HoldAfterInterruptedPick(std::int64_t now_us);
  // Write-ahead for the caller's pick journal: each new phase of a pick waits, holding the
  // phase before's goal and tools, until ConfirmPhaseRecorded (status().phase_to_record is the
  // phase to write).
  void RecordPhasesBeforeActing() { sequencer_.RecordPhasesBeforeActing(); }
  void ConfirmPhaseRecorded(std::int64_t now_us);

  // One control cycle: the setpoint for the bus and the tool command.
  const ControlOutput& Tick(std::int64_t now_us, double dt_s);

  const ControllerStatus& status() const { return status_; }
  bool PopEvent(ControllerEvent* event) { return events_.Pop(event); }
  const kinematics::ArmModel& arm() const { return ik_.model(); }

 private:
  // `pose` in radians; throws config::ConfigError naming the joint outside its limits.
  JointVector CheckedPose(const config::JointPoseDeg& pose, const char* field_prefix) const;
  CommandResult Refuse(CommandKind kind, std::string_view reason, std::int64_t now_us);
  CommandResult SetMode(RobotMode mode, std::int64_t now_us);
  // Why a pick cannot start now, or empty.
  std::string_view PickBlocker(std::int64_t now_us);
  CommandResult RequestPick(std::int64_t now_us);
  void StartRequestedPick(std::int64_t now_us);
  CommandResult StartPick(std::int64_t now_us);
  void StopArm(RobotMode mode, FaultCode code, int joint, std::string_view what,
               std::int64_t now_us);
  // What stopped the joint, e.g. "servo silent, 5 replies lost in a row", in fault_text_.
  std::string_view DescribeServoFault(const FeedbackVerdict& verdict,
                                      const hardware::JointFeedback& joint);
  void ReportToleratedCorruption(const FeedbackVerdict& verdict,
                                 const hardware::JointFeedback& joint, std::int64_t now_us);
  void FollowLinkChanges(const SafetyDecision& decision, std::int64_t now_us);
  void RunPick(const SafetyDecision& decision, std::int64_t now_us, double dt_s);
  void EndPick(const HarvestStep& step, std::int64_t now_us);
  bool ModeGoal(const SafetyDecision& decision, JointVector* goal) const;
  // A first tracking target (after tracking on, re-arm, the hand's return) was accepted: near
  // ones are followed, far ones approached slowly or refused (motion.engage_far).
  void EngageFirstTarget(std::int64_t now_us);
  // This cycle's speed setting: the operator's, or the approach speed while engaging.
  double SpeedScaleFor(const JointVector& goal, std::int64_t now_us);
  // The passive items, then the active joint check (refused with the reason when unsafe).
  CommandResult StartSelfCheck(std::int64_t now_us);
  std::string_view SelfCheckBlocker(std::int64_t now_us);
  void CheckPassiveItems(std::int64_t now_us);
  void RunJointCheck(const SafetyDecision& decision, std::int64_t now_us, double dt_s);
  void ReportJointCheck(int joint, std::int64_t now_us);
  // Ends a running joint check early (e-stop, fault, link loss): the arm brakes where it is.
  void AbortJointCheck(std::string_view why, std::int64_t now_us);
  void FinishJointCheck(std::int64_t now_us);

  config::RobotConfig config_;
  kinematics::InverseKinematics ik_;
  TargetValidator validator_;
  SafetySupervisor safety_;
  FeedbackMonitor feedback_monitor_;
  MotionLimiter limiter_;
  HarvestSequencer sequencer_;
  JointSelfCheck joint_check_;
  bool joint_check_passed_ = false;  // since start: self_check.before_tracking is satisfied
  EventQueue events_;

  JointVector ready_joints_ = JointVector::Zero();
  JointVector basket_joints_ = JointVector::Zero();
  JointVector zero_joints_ = JointVector::Zero();
  JointVector tracking_goal_ = JointVector::Zero();
  JointVector pick_goal_ = JointVector::Zero();
  JointVector measured_ = JointVector::Zero();
  JointVector measured_load_ = JointVector::Zero();
  bool target_reachable_ = true;
  // Engaging a target without a jump: kPending until the first target after tracking on,
  // kApproaching while a far one is followed at the approach speed.
  enum class Engage : std::uint8_t { kEngaged, kPending, kApproaching };
  Engage engage_ = Engage::kEngaged;
  bool feedback_ok_ = false;
  LinkState previous_link_ = LinkState::kNever;
  std::uint32_t pick_number_ = 0;
  std::int64_t pick_requested_until_us_ = 0;  // a pick waits for the arm until then; 0 = none
  // Where the gripper was going when the pick was asked for, m (forward kinematics done once).
  Eigen::Vector3d requested_pick_point_m_ = Eigen::Vector3d::Zero();
  ControllerStatus status_;
  ControlOutput output_;
  std::array<char, 96> fault_text_{};  // scratch for fault messages, so they never allocate
};

}  // namespace handpick::robot
