// Maps each generated C type of the wire contract to its topic name, descriptor and role,
// expanded from the topic table in shared/wire/wire_topics.h.
// Topic names use only [A-Za-z0-9_] so every DDS implementation and tool accepts them.
#pragma once

#include <concepts>
#include <cstdint>

#include "handpick.h"
#include "shared/dds/qos.h"
#include "shared/wire/wire_topics.h"

namespace handpick::dds {

// Specialised below for every topic type; a type without a specialisation is not a topic.
template <class T>
struct TopicTraits;

// One specialisation per row of the wire contract's topic table.
#define HANDPICK_DDS_TOPIC(id, c_type, dds_name, role, mirror)                   \
  template <>                                                                    \
  struct TopicTraits<c_type> {                                                   \
    static constexpr const char* kName = dds_name;                               \
    static constexpr Role kRole = Role::role;                                    \
    static const dds_topic_descriptor_t* Descriptor() { return &c_type##_desc; } \
  };
HANDPICK_WIRE_TOPICS(HANDPICK_DDS_TOPIC)
#undef HANDPICK_DDS_TOPIC

// A wire-contract topic type: keyed by a fixed-size robot_id and carrying wire_version.
template <class T>
concept WireType = requires(const T& sample) {
  { TopicTraits<T>::kName } -> std::convertible_to<const char*>;
  { TopicTraits<T>::Descriptor() } -> std::same_as<const dds_topic_descriptor_t*>;
  { sample.robot_id[0] } -> std::convertible_to<char>;
  { sample.wire_version } -> std::convertible_to<std::uint32_t>;
};

}  // namespace handpick::dds
