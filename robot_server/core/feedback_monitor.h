// Watches servo feedback for the conditions that must stop the arm: a joint the bus gave up
// on, error bits, temperature above the limit, load above the limit for too long. Corrupted
// replies are tolerated when the configuration says so (the joint keeps its last good reading)
// and reported as warnings; only a joint left without a good reply too long stops the arm.
#pragma once

#include <array>
#include <cstdint>

#include "handpick/config/robot.pb.h"
#include "robot_server/core/controller_events.h"
#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::robot {

struct FeedbackVerdict {
  FaultCode code = FaultCode::kNone;  // kNone: nothing wrong
  int joint = -1;
  double value = 0;  // the offending temperature (degC), load, error bits, gap (ms) or count
  bool stop = true;  // false: a tolerated condition, reported as a warning only
};

class FeedbackMonitor {
 public:
  explicit FeedbackMonitor(const config::SafetyConfig& config);

  // Room for one stopping condition and one warning per joint.
  using Verdicts = std::array<FeedbackVerdict, 2 * hardware::kJointCount>;

  // Judges one read of every joint at `now_us`, writes the new conditions to `out` and returns
  // how many. Each stopping condition is reported once per joint until it changes; tolerated
  // corrupt replies at most once per corrupt_report_interval_ms per joint.
  int Check(const hardware::JointFeedbacks& feedback, std::int64_t now_us, Verdicts* out);
  // Forgets reported conditions (after a fault reset) so persisting ones are reported again.
  void Reset();

 private:
  FeedbackVerdict Judge(const hardware::JointFeedback& joint, int index, std::int64_t now_us);
  // The stopping verdict of a joint whose last read failed, or none while it is tolerated.
  FeedbackVerdict JudgeFailedRead(const hardware::JointFeedback& joint, int index,
                                  std::int64_t now_us) const;
  // A warning about corrupt replies tolerated since the last one, when one is due.
  bool CorruptNotice(const hardware::JointFeedback& joint, int index, std::int64_t now_us,
                     FeedbackVerdict* notice);
  void NoteGoodRead(const hardware::JointFeedback& joint, int index, std::int64_t now_us);

  double max_temperature_c_;
  double max_load_;
  std::int64_t overload_hold_us_;
  bool tolerate_corrupt_;
  std::int64_t max_gap_us_;
  std::int64_t corrupt_report_us_;
  std::array<std::int64_t, hardware::kJointCount> overload_since_us_{};
  std::array<FaultCode, hardware::kJointCount> reported_{};
  std::array<std::int64_t, hardware::kJointCount> last_good_us_{};
  std::array<std::uint64_t, hardware::kJointCount> corrupt_at_good_{};
  std::array<std::uint64_t, hardware::kJointCount> corrupt_reported_{};
  std::array<std::int64_t, hardware::kJointCount> next_corrupt_report_us_{};
};

}  // namespace handpick::robot
