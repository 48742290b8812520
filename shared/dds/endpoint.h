// The type-independent parts of Reader<T> and Writer<T>: entity creation with QoS, filters
// and listeners, and status queries. Start-up functions throw DdsError; queries return values.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "shared/dds/entity.h"
#include "shared/dds/listener.h"
#include "shared/dds/participant.h"
#include "shared/dds/qos.h"
#include "shared/dds/status.h"

namespace handpick::dds {

// Keeps only samples whose robot_id equals `robot_id`; the robot_id field must be first in the
// sample (true for every type of the wire contract).
bool RobotIdFilter(const void* sample, void* robot_id);

// Owns a reader entity, the listener callbacks and the robot filter it was created with.
class ReaderEndpoint {
 public:
  // `robot_id` empty: every robot. Throws DdsError.
  ReaderEndpoint(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                 const char* topic_name, std::string_view robot_id, const Qos& qos,
                 ReaderEvents events);

  dds_entity_t handle() const { return reader_.get(); }
  const char* topic_name() const { return topic_name_; }

  Result<dds_requested_deadline_missed_status_t> DeadlineMissed() const;
  Result<dds_liveliness_changed_status_t> Liveliness() const;
  Result<dds_subscription_matched_status_t> Matched() const;
  Result<dds_requested_incompatible_qos_status_t> IncompatibleQos() const;
  // Blocks (start-up and tests only) until at least `writers` writers match or `timeout`.
  Status WaitForMatched(std::uint32_t writers, std::chrono::milliseconds timeout) const;

 private:
  const char* topic_name_;
  std::unique_ptr<std::string> robot_id_;  // stable address for the topic filter
  std::unique_ptr<ReaderEvents> events_;   // stable address for the listener
  Entity topic_;
  Entity reader_;
};

// Owns a writer entity and its listener callbacks.
class WriterEndpoint {
 public:
  WriterEndpoint(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                 const char* topic_name, const Qos& qos, WriterEvents events);

  dds_entity_t handle() const { return writer_.get(); }
  const char* topic_name() const { return topic_name_; }

  Status Write(const void* sample) const;
  Result<dds_publication_matched_status_t> Matched() const;
  Result<dds_offered_deadline_missed_status_t> DeadlineMissed() const;
  Result<dds_offered_incompatible_qos_status_t> IncompatibleQos() const;
  // Blocks (start-up and tests only) until at least `readers` readers match or `timeout`.
  Status WaitForMatched(std::uint32_t readers, std::chrono::milliseconds timeout) const;
  // Blocks until every matched reliable reader acknowledged all samples, or `timeout`.
  Status WaitForAcks(std::chrono::milliseconds timeout) const;

 private:
  const char* topic_name_;
  std::unique_ptr<WriterEvents> events_;
  Entity topic_;
  Entity writer_;
};

}  // namespace handpick::dds
