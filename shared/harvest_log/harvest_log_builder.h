// Turns the samples a robot publishes (status, joint states, harvest events, faults) into
// harvest-log rows: the robot server feeds it what it writes, a monitor what it receives, so
// both logs read the same way. Every time is the robot's wall clock from the samples. Nothing
// here allocates: the robot calls it in its loop.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "handpick_robot.h"
#include "shared/harvest_log/harvest_log_db.h"
#include "shared/kinematics/arm_model.h"

namespace handpick::harvest_log {

// Where finished rows go (the writer's queue, or a vector in tests).
class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void Put(const LogRow& row) = 0;
};

// Keeps nothing: where the rows go when no log is kept.
class DiscardingRowSink : public RowSink {
 public:
  void Put(const LogRow&) override {}
};

class HarvestLogBuilder {
 public:
  // `arm` turns the joint goals at a pick's start into its target point; without it the
  // pick rows keep the joints only.
  explicit HarvestLogBuilder(RowSink& sink, std::optional<kinematics::ArmModel> arm = {})
      : sink_(sink), arm_(arm) {}

  void Add(const handpick_RobotStatus& status);
  void Add(const handpick_JointState& joints);
  void Add(const handpick_HarvestEvent& event);
  void Add(const handpick_Fault& fault);
  // Emits the session row now (at shutdown; otherwise on each pick, fault and minute).
  void FlushSession();

  bool pick_open() const { return pick_open_; }

 private:
  void EnterSession(std::uint64_t session_id, std::int64_t time_us, const char* robot_id);
  void AdvanceTo(std::int64_t time_us);
  void ClosePhase(std::int64_t time_us);
  void OpenPick(const handpick_HarvestEvent& event, std::int64_t start_us,
                handpick_HarvestPhase phase);
  void ClosePick(std::int64_t end_us, handpick_HarvestOutcome outcome, const char* reason);
  void EmitSession();

  void RecordTarget();

  RowSink& sink_;
  std::optional<kinematics::ArmModel> arm_;
  bool session_open_ = false;
  SessionRow session_{};
  std::int64_t last_session_emit_us_ = 0;
  bool pick_open_ = false;
  PickRow pick_{};
  handpick_HarvestPhase phase_ = handpick_PHASE_IDLE;
  std::int64_t phase_since_us_ = 0;
  // From the newest status and joint state.
  std::int64_t now_us_ = 0;
  bool tracking_ = false;
  bool cutter_on_ = false;
  bool goals_known_ = false;
  std::array<double, kArmJointCount> goals_rad_{};
  bool link_down_ = false;
  std::int64_t link_down_since_us_ = 0;
  std::uint64_t targets_rejected_ = 0;
  std::uint64_t targets_late_ = 0;
  std::uint64_t rejected_at_session_start_ = 0;
  std::uint64_t late_at_session_start_ = 0;
};

}  // namespace handpick::harvest_log
