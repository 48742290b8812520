#include "shared/kinematics/ik_result.h"

namespace handpick::kinematics {

const char* StatusToken(IkStatus status) {
  switch (status) {
    case IkStatus::kOk:
      return "ok";
    case IkStatus::kInvalidInput:
      return "invalid_input";
    case IkStatus::kOutOfReach:
      return "out_of_reach";
    case IkStatus::kInsideDeadZone:
      return "inside_dead_zone";
    case IkStatus::kInterference:
      return "interference";
    case IkStatus::kIncorrect:
      return "incorrect";
    case IkStatus::kJointLimit:
      return "joint_limit";
  }
  return "unknown";
}

const char* StatusMessage(IkStatus status) {
  switch (status) {
    case IkStatus::kOk:
      return "solved: the selected joints reach the target";
    case IkStatus::kInvalidInput:
      return "the target, pitch or current joint state has a NaN or infinite value; send finite "
             "numbers";
    case IkStatus::kOutOfReach:
      return "the target is beyond the arm's reach at this pitch; move it closer to the shoulder";
    case IkStatus::kInsideDeadZone:
      return "the target is inside the dead zone (too close to the shoulder for the elbow to fold, "
             "or on the waist axis); move it outward";
    case IkStatus::kInterference:
      return "every solution puts the wrist into the waist column or below the base limit; move "
             "the target or change the pitch";
    case IkStatus::kIncorrect:
      return "no solution reproduces the target within the correctness tolerance (numerically "
             "degenerate pose); nudge the target";
    case IkStatus::kJointLimit:
      return "every solution needs a joint outside its configured limits; move the target or "
             "change the pitch";
  }
  return "unknown status";
}

}  // namespace handpick::kinematics
