// Typed writer of one wire-contract topic. Write() never throws or allocates; a reliable
// writer whose reader queue is full blocks at most RoleTiming::reliable_max_blocking.
#pragma once

#include <optional>

#include "shared/dds/endpoint.h"
#include "shared/dds/topic_traits.h"

namespace handpick::dds {

struct WriterOptions {
  // Default: QosFor(TopicTraits<T>::kRole) with default RoleTiming.
  std::optional<Qos> qos{};
  WriterEvents events{};
};

template <WireType T>
class Writer {
 public:
  explicit Writer(const Participant& participant, WriterOptions options = {})
      : endpoint_(participant, TopicTraits<T>::Descriptor(), TopicTraits<T>::kName,
                  options.qos ? *options.qos : QosFor(TopicTraits<T>::kRole),
                  std::move(options.events)) {}

  // Publishes `sample` (stamp wire_version with MakeSample() or kWireVersion first).
  Status Write(const T& sample) const { return endpoint_.Write(&sample); }

  Result<dds_publication_matched_status_t> Matched() const { return endpoint_.Matched(); }
  Result<dds_offered_deadline_missed_status_t> DeadlineMissed() const {
    return endpoint_.DeadlineMissed();
  }
  Result<dds_offered_incompatible_qos_status_t> IncompatibleQos() const {
    return endpoint_.IncompatibleQos();
  }
  Status WaitForMatched(std::uint32_t readers, std::chrono::milliseconds timeout) const {
    return endpoint_.WaitForMatched(readers, timeout);
  }
  Status WaitForAcks(std::chrono::milliseconds timeout) const {
    return endpoint_.WaitForAcks(timeout);
  }

  dds_entity_t handle() const { return endpoint_.handle(); }
  static constexpr const char* topic_name() { return TopicTraits<T>::kName; }

 private:
  WriterEndpoint endpoint_;
};

}  // namespace handpick::dds
