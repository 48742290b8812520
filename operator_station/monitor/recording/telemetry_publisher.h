// Republishes recorded protobuf telemetry on DDS: parses each message into its mirror,
// converts it back to the wire type and writes it with the topic's own QoS.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "shared/dds/participant.h"
#include "shared/dds/status.h"
#include "shared/wire/topic_catalog.h"

namespace handpick::recording {

enum class PublishResult {
  kPublished,
  kUndecodable,  // the bytes do not parse as the topic's protobuf message
  kWriteFailed,  // DDS refused the sample (see the logged status)
};

class TelemetryPublisher {
 public:
  // Creates a writer for each of `topics` (start-up; throws dds::DdsError).
  TelemetryPublisher(const dds::Participant& participant, std::span<const wire::TopicId> topics);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  // True when `topic` has a writer here.
  bool Publishes(wire::TopicId topic) const;
  // Decodes `data` as `topic`'s protobuf mirror and writes it.
  PublishResult Publish(wire::TopicId topic, std::string_view data);
  // The status of the last failed write.
  const dds::Status& last_error() const { return last_error_; }

  // One topic's writer (defined in the .cc; public only so the typed writers can derive).
  class TopicWriter;

 private:
  std::array<std::unique_ptr<TopicWriter>, wire::kAllTopics.size()> writers_;
  dds::Status last_error_;
};

}  // namespace handpick::recording
