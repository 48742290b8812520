// The active self-check (issue 17): each joint in turn steps out by self_check.step_deg at low
// speed and back. Per joint it judges whether the reading followed the goal and which way it
// moved, how far it lagged, and, where gravity loads the joint, whether the load it needed has
// the sign and size the arm's gravity model predicts: a wrong `direction` or swapped ids are
// invisible in a position servo's own readings but show there. Where gravity cannot tell (the
// waist), the joint holds at the stepped pose and the person is asked whether it moved as it
// should (self_check.confirm_by_eye). A phase machine stepped once
// per control cycle like HarvestSequencer: time and feedback are passed in, the caller moves
// the arm toward goal() at speed_scale() and reports its arrival. No allocation after
// construction.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "handpick/config/robot.pb.h"
#include "robot_server/hardware/joint_bus_interface.h"
#include "robot_server/hardware/sim/arm_gravity_model.h"
#include "shared/kinematics/arm_model.h"
#include "shared/kinematics/joint_vector.h"

namespace handpick::robot {

using kinematics::JointVector;

enum class JointCheckVerdict : std::uint8_t {
  kNotRun,
  kRunning,
  kPassed,
  kConfirmed,       // passed, its direction confirmed by the person (gravity could not tell)
  kAwaitingAnswer,  // holds at the stepped pose until the person answers
  kNoFollow,        // the reading stayed (servo in wheel mode, unpowered, broken feedback)
  kReversed,        // the reading moved against the goal
  kFellShort,       // it moved the right way but did not reach the goal in time
  kLagging,         // it followed, too far behind the goal
  kLoadDisagrees,   // the gravity load has the wrong sign or is far too small
  kDenied,          // the person saw it move otherwise
  kUnanswered,      // nobody answered within self_check.confirm_timeout_ms
  kAborted,         // e-stop, link loss or a servo fault ended the check first
};
std::string_view JointCheckVerdictName(JointCheckVerdict verdict);
bool IsFailure(JointCheckVerdict verdict);
bool IsPass(JointCheckVerdict verdict);

// What a cycle of the check brought about.
enum class SelfCheckEvent : std::uint8_t {
  kNone,
  kJointDone,  // a joint's result is final (see last_finished())
  kQuestion,   // a joint waits for the person's answer (see DescribeQuestion())
};

struct JointCheckResult {
  JointCheckVerdict verdict = JointCheckVerdict::kNotRun;
  double step_rad = 0;       // the commanded step (signed)
  double moved_rad = 0;      // how far the reading moved, same sign convention
  double max_lag_rad = 0;    // largest |goal - reading| while stepping out and back
  double load = 0;           // mean load at the stepped pose (fraction of stall torque)
  double expected_load = 0;  // what gravity needs there by the arm's model
  bool load_judged = false;  // |expected_load| was large enough to tell a direction
};

// What the caller feeds in each cycle: the setpoint it sends (the motion limiter's), whether
// that setpoint arrived at goal(), and the servos' readings.
struct SelfCheckInput {
  JointVector setpoint = JointVector::Zero();
  bool arrived = false;
  JointVector position = JointVector::Zero();
  JointVector load = JointVector::Zero();
};

class JointSelfCheck {
 public:
  // `max_speed_rad_s`: each joint's speed at speed scale 1 (motion limits).
  JointSelfCheck(const config::SelfCheckConfig& config, const kinematics::ArmModel& arm,
                 const hardware::GravityLoadModel& gravity, const JointVector& max_speed_rad_s);

  // Why the check cannot start from `pose` (a step would come near a joint limit), or empty.
  // Uses `reason_buffer` for the text; no allocation.
  std::string_view Blocker(const JointVector& pose);
  // Begins at `pose` (the arm at rest there). Call only when Blocker() is empty.
  void Start(const JointVector& pose, std::int64_t now_us);
  // Advances the check. The arm should then move toward goal() at speed_scale().
  SelfCheckEvent Update(const SelfCheckInput& input, std::int64_t now_us);
  // The person's answer to the waiting question; false when none waits.
  bool Answer(bool moved_as_asked);
  // The waiting question, e.g. "self-check: did the waist just turn counter-clockwise (seen
  // from above)? answer y or n"; fits a Fault's text.
  void DescribeQuestion(char* out, std::size_t size) const;
  // Ends at once: the joint under test and those not run are marked aborted.
  void Abort();

  bool active() const { return phase_ != Phase::kIdle; }
  const JointVector& goal() const { return goal_; }
  double speed_scale() const { return speed_scale_; }
  // The joint whose result Update() last finalised.
  int last_finished() const { return last_finished_; }
  // The joint under test.
  int joint() const { return joint_; }
  const std::array<JointCheckResult, hardware::kJointCount>& results() const { return results_; }
  // True when every joint passed.
  bool passed() const;

 private:
  enum class Phase : std::uint8_t {
    kIdle,
    kRestBefore,
    kOut,
    kHoldOut,
    kAwaitAnswer,
    kBack,
    kHoldBack,
  };
  enum class Reply : std::uint8_t { kNone, kYes, kNo };
  // Ends the stepped pose: asks when gravity could not judge a followed step, else goes back.
  SelfCheckEvent LeaveStep(std::int64_t now_us);
  void Enter(Phase phase, std::int64_t now_us);
  void BeginJoint(int joint, std::int64_t now_us);
  void JudgeOut(const SelfCheckInput& input);
  void JudgeLoad(JointCheckResult* result) const;
  // Ends the current joint; returns true (a result is final).
  SelfCheckEvent FinishJoint(std::int64_t now_us);

  config::SelfCheckConfig config_;
  kinematics::ArmModel arm_;
  hardware::GravityLoadModel gravity_;
  JointVector max_speed_rad_s_;
  Phase phase_ = Phase::kIdle;
  int joint_ = 0;
  int last_finished_ = -1;
  std::int64_t phase_start_us_ = 0;
  JointVector start_ = JointVector::Zero();
  JointVector goal_ = JointVector::Zero();
  double speed_scale_ = 0;
  double reading_before_ = 0;
  double load_sum_ = 0;
  int load_samples_ = 0;
  Reply answer_ = Reply::kNone;
  std::array<JointCheckResult, hardware::kJointCount> results_{};
  std::array<char, 96> reason_{};
};

// What was measured, e.g. "+5.0/+5.0 deg lag 1.2 load +0.21 grav +0.20" (moved/step; "grav
// ~0" when gravity is too small to tell a direction; fits a status item's 63 characters), or
// the verdict's name when nothing was measured.
void DescribeJointMeasurement(const JointCheckResult& result, char* out, std::size_t size);
// One line about one joint's result, e.g. "self-check shoulder: passed: +5.0/+5.0 deg lag 1.2
// load +0.21 grav +0.20"; at most 95 characters (a Fault's text).
void DescribeJointCheck(int joint, const JointCheckResult& result, char* out, std::size_t size);

}  // namespace handpick::robot
