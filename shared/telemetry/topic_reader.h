// A DDS reader of one handpick topic that converts each sample into its protobuf mirror,
// reusing one message object, so draining allocates nothing in steady state. Type-erased so
// a tap holds the eight topics in one list.
#pragma once

#include <google/protobuf/message.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "shared/dds/qos.h"
#include "shared/dds/status.h"
#include "shared/wire/topic_catalog.h"

namespace handpick::telemetry {

// One sample as a converted message; everything is valid only during the sink call.
struct TakenSample {
  wire::TopicId topic;
  std::string_view robot_id;
  std::int64_t source_time_ns;               // the writer's DDS source timestamp
  const google::protobuf::Message& message;  // the protobuf mirror of the sample
  const void* wire_sample;                   // the C struct (handpick_JointState, ...)
};

using SampleSink = std::function<void(const TakenSample&)>;

struct TopicReaderOptions {
  std::string robot_id{};  // "" = every robot
  dds::Qos qos;
  std::size_t max_samples_per_take = 64;
};

class TopicReader {
 public:
  virtual ~TopicReader() = default;
  virtual wire::TopicId topic() const = 0;
  // The DDS reader, for a WaitSet.
  virtual dds_entity_t handle() const = 0;
  // Takes everything that has arrived and calls `sink` once per sample, in order.
  virtual dds::Status Drain(const SampleSink& sink) = 0;
};

}  // namespace handpick::telemetry
