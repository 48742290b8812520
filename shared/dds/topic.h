// A typed topic of the wire contract on one participant.
#pragma once

#include "shared/dds/entity.h"
#include "shared/dds/participant.h"
#include "shared/dds/topic_traits.h"

namespace handpick::dds {

// Creates a topic entity for `descriptor` named `name`; throws DdsError on failure.
Entity CreateTopicEntity(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                         const char* name);

// Each Topic is its own topic entity, so a filter set on one (see Reader's robot_id) never
// affects the readers of another.
template <WireType T>
class Topic {
 public:
  explicit Topic(const Participant& participant)
      : entity_(CreateTopicEntity(participant, TopicTraits<T>::Descriptor(), name())) {}

  static constexpr const char* name() { return TopicTraits<T>::kName; }
  dds_entity_t handle() const { return entity_.get(); }

 private:
  Entity entity_;
};

}  // namespace handpick::dds
