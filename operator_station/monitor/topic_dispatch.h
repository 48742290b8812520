// Calls a generic function with the C type of a topic chosen at run time, so one template
// serves every topic (echo, recorders) instead of eight copies.
#pragma once

#include <type_traits>
#include <utility>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "operator_station/monitor/topic_catalog.h"

namespace handpick::monitor {

// Calls `visit(std::type_identity<T>{})` with T the sample type of `topic`; returns its result.
template <class Visitor>
decltype(auto) VisitTopicType(TopicId topic, Visitor&& visit) {
  switch (topic) {
    case TopicId::kTargetPose:
      return visit(std::type_identity<handpick_TargetPose>{});
    case TopicId::kGestureEvent:
      return visit(std::type_identity<handpick_GestureEvent>{});
    case TopicId::kOperatorCommand:
      return visit(std::type_identity<handpick_OperatorCommand>{});
    case TopicId::kHandFrame:
      return visit(std::type_identity<handpick_HandFrameSample>{});
    case TopicId::kJointState:
      return visit(std::type_identity<handpick_JointState>{});
    case TopicId::kRobotStatus:
      return visit(std::type_identity<handpick_RobotStatus>{});
    case TopicId::kHarvestEvent:
      return visit(std::type_identity<handpick_HarvestEvent>{});
    case TopicId::kFault:
      break;
  }
  return visit(std::type_identity<handpick_Fault>{});
}

}  // namespace handpick::monitor
