// The one-button harvest (seed §2.8.2) as a table-driven state machine: grip, cut, twist,
// retreat, over the basket, release, return to where tracking left off. Every step has a
// timeout; an abort switches the cutter off and holds the arm where it is. Pure: time is
// passed in, and the arm's arrival is reported by the caller.
#pragma once

#include <cstdint>
#include <string_view>

#include "handpick/config/robot.pb.h"
#include "shared/kinematics/joint_vector.h"

namespace handpick::robot {

using kinematics::JointVector;

enum class HarvestPhase : std::uint8_t {
  kIdle, kGrip, kCut, kTwist, kRetreat, kToBasket, kRelease, kReturn,
};
std::string_view HarvestPhaseName(HarvestPhase phase);

enum class PickOutcome : std::uint8_t { kNone, kCompleted, kAborted };

enum class AbortReason : std::uint8_t {
  kNone, kStepTimeout, kEmergencyStop, kLinkLost, kServoFault, kCommand,
};
std::string_view AbortReasonName(AbortReason reason);

// What the gripper, wrist twist and cutter should do.
struct ToolCommand {
  double gripper_deg = 0;
  double twist_deg = 0;
  bool cutter_on = false;
};

// Joint positions a pick visits, computed once when it starts.
struct PickPlan {
  JointVector start = JointVector::Zero();    // where tracking left off
  JointVector retreat = JointVector::Zero();  // backed off from the fruit after the cut
  JointVector basket = JointVector::Zero();   // over the basket
};

struct HarvestStep {
  HarvestPhase phase = HarvestPhase::kIdle;
  JointVector joint_goal = JointVector::Zero();
  ToolCommand tools;
  PickOutcome finished = PickOutcome::kNone;  // set on the step a pick ends
  AbortReason abort_reason = AbortReason::kNone;
};

class HarvestSequencer {
 public:
  explicit HarvestSequencer(const config::HarvestConfig& config);

  // Begins a pick; the arm is at plan.start.
  void Start(const PickPlan& plan, std::int64_t now_us);
  // Advances the pick. `arm_arrived` tells whether the arm reached the last joint goal.
  HarvestStep Update(std::int64_t now_us, bool arm_arrived);
  // Ends the pick at once: cutter off, the arm holds at `hold`.
  HarvestStep Abort(AbortReason reason, const JointVector& hold, std::int64_t now_us);

  // Write-ahead for the pick journal: from now on a new phase of a pick takes effect only once
  // the caller confirms it is recorded (ConfirmPhaseRecorded). Until then Update keeps the
  // outputs of the phase before, so a crash in between never leaves the arm in a phase the
  // journal does not know. The end of a pick is not held: the arm is back by then.
  void RecordPhasesBeforeActing() { record_first_ = true; }
  // The pending phase is recorded: it takes effect, and its own time starts, at `now_us`.
  void ConfirmPhaseRecorded(std::int64_t now_us);

  bool active() const { return phase_ != HarvestPhase::kIdle; }
  // The phase in effect: the one whose goal and tools Update returns.
  HarvestPhase phase() const { return awaiting_record_ ? held_.phase : phase_; }
  // The phase to record: the one awaiting its record, else phase().
  HarvestPhase phase_to_record() const { return phase_; }
  // Tool command at rest (gripper open, twist at rest, cutter off).
  ToolCommand RestTools() const;
  // Duration of the last finished pick, seconds.
  double last_duration_s() const { return last_duration_s_; }

 private:
  HarvestStep Current() const;
  bool PhaseDone(std::int64_t now_us, bool arm_arrived) const;
  void Enter(HarvestPhase phase, std::int64_t now_us);
  HarvestStep Finish(PickOutcome outcome, AbortReason reason, std::int64_t now_us);

  config::HarvestConfig config_;
  PickPlan plan_;
  HarvestPhase phase_ = HarvestPhase::kIdle;
  bool record_first_ = false;
  bool awaiting_record_ = false;  // phase_ is entered but not yet recorded
  bool took_effect_ = false;      // recorded since the last Update: its goal has not gone out
  HarvestStep held_;              // the outputs in effect meanwhile: the phase before's
  std::int64_t pick_start_us_ = 0;
  std::int64_t phase_start_us_ = 0;
  JointVector hold_ = JointVector::Zero();
  double last_duration_s_ = 0;
};

}  // namespace handpick::robot
