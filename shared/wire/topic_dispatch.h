// Calls a generic function with the C type of a topic chosen at run time, so one template
// serves every topic (echo, recorders) instead of eight copies.
#pragma once

#include <type_traits>
#include <utility>

#include "handpick_camera_signal.h"
#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/wire/topic_catalog.h"

namespace handpick::wire {

// Calls `visit(std::type_identity<T>{})` with T the sample type of `topic`; returns its result.
// A value outside TopicId visits the last topic, so every path returns.
template <class Visitor>
decltype(auto) VisitTopicType(TopicId topic, Visitor&& visit) {
  switch (topic) {
#define HANDPICK_WIRE_VISIT_CASE(id, c_type, dds_name, role, mirror) \
  case TopicId::id:                                                  \
    return visit(std::type_identity<c_type>{});
    HANDPICK_WIRE_TOPICS(HANDPICK_WIRE_VISIT_CASE)
#undef HANDPICK_WIRE_VISIT_CASE
  }
  return VisitTopicType(kAllTopics.back(), std::forward<Visitor>(visit));
}

}  // namespace handpick::wire
