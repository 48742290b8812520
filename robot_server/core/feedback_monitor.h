// Watches servo feedback for the conditions that must stop the arm: a joint the bus gave up
// on, error bits, temperature above the limit, load above the limit for too long.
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
  double value = 0;  // the offending temperature, load or error bits
};

class FeedbackMonitor {
 public:
  explicit FeedbackMonitor(const config::SafetyConfig& config);

  using Verdicts = std::array<FeedbackVerdict, hardware::kJointCount>;

  // Judges one read of every joint at `now_us`, writes the new stopping conditions to `out`
  // and returns how many. Each condition is reported once per joint until it changes.
  int Check(const hardware::JointFeedbacks& feedback, std::int64_t now_us, Verdicts* out);
  // Forgets reported conditions (after a fault reset) so persisting ones are reported again.
  void Reset();

 private:
  FeedbackVerdict Judge(const hardware::JointFeedback& joint, int index, std::int64_t now_us);

  double max_temperature_c_;
  double max_load_;
  std::int64_t overload_hold_us_;
  std::array<std::int64_t, hardware::kJointCount> overload_since_us_{};
  std::array<FaultCode, hardware::kJointCount> reported_{};
};

}  // namespace handpick::robot
