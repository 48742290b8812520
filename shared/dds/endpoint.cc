#include "shared/dds/endpoint.h"

#include <fmt/format.h>

#include <cstring>
#include <thread>

#include "handpick.h"
#include "shared/dds/security_identity_registry.h"
#include "shared/dds/topic.h"

namespace handpick::dds {
namespace {

constexpr auto kMatchPollInterval = std::chrono::milliseconds(5);

// Polls `count_of()` until it reaches `wanted` or `timeout` passes (start-up only).
template <class CountFn>
Status PollUntilMatched(CountFn count_of, std::uint32_t wanted, std::chrono::milliseconds timeout,
                        const char* operation, const char* topic) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const Result<std::uint32_t> count = count_of();
    if (!count.ok()) return count.status();
    if (*count >= wanted) return Status();
    if (std::chrono::steady_clock::now() >= deadline) {
      return Status(DDS_RETCODE_TIMEOUT, operation, topic);
    }
    std::this_thread::sleep_for(kMatchPollInterval);
  }
}

// Reads one communication status of `entity` with Cyclone's getter `get`.
template <class StatusT, class Getter>
Result<StatusT> GetStatus(dds_entity_t entity, Getter get, const char* operation,
                          const char* topic) {
  StatusT status{};
  const dds_return_t rc = get(entity, &status);
  if (rc < 0) return Status(rc, operation, topic);
  return status;
}

// What to do when creating an endpoint failed with `rc`.
std::string CreationAdvice(dds_return_t rc, const Participant& participant, const char* topic_name,
                           EndpointKind kind) {
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) {
    return DescribeEndpointRefusal(participant.handle(), topic_name, kind);
  }
  return fmt::format(
      "the QoS or the topic type for '{}' is invalid; this is a programming error "
      "in the program that creates it",
      topic_name);
}

}  // namespace

Entity CreateTopicEntity(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                         const char* name) {
  const dds_entity_t topic =
      ThrowIfError(dds_create_topic(participant.handle(), descriptor, name, nullptr, nullptr),
                   fmt::format("cannot create DDS topic '{}'", name),
                   "another program may use this topic name with a different type");
  return Entity(topic);
}

bool RobotIdFilter(const void* sample, void* robot_id) {
  const char* sample_id = static_cast<const char*>(sample);
  return std::strncmp(sample_id, static_cast<const std::string*>(robot_id)->c_str(),
                      sizeof(handpick_RobotId)) == 0;
}

ReaderEndpoint::ReaderEndpoint(const Participant& participant,
                               const dds_topic_descriptor_t* descriptor, const char* topic_name,
                               std::string_view robot_id, const Qos& qos, ReaderEvents events)
    : topic_name_(topic_name),
      robot_id_(std::make_unique<std::string>(robot_id)),
      events_(std::make_unique<ReaderEvents>(std::move(events))),
      topic_(CreateTopicEntity(participant, descriptor, topic_name)) {
  if (robot_id_->size() >= sizeof(handpick_RobotId)) {
    throw DdsError(fmt::format("robot id '{}' is longer than {} characters", *robot_id_,
                               sizeof(handpick_RobotId) - 1),
                   DDS_RETCODE_BAD_PARAMETER);
  }
  if (!robot_id_->empty()) {
    ThrowIfError(dds_set_topic_filter_and_arg(topic_.get(), RobotIdFilter, robot_id_.get()),
                 fmt::format("cannot filter topic '{}' by robot id", topic_name),
                 CreationAdvice(DDS_RETCODE_ERROR, participant, topic_name, EndpointKind::kReader));
  }
  const Listener listener = Listener::ForReader(events_.get());
  const dds_entity_t reader =
      dds_create_reader(participant.handle(), topic_.get(), qos.get(), listener.get());
  reader_ =
      Entity(ThrowIfError(reader, fmt::format("cannot create a DDS reader for '{}'", topic_name),
                          CreationAdvice(reader, participant, topic_name, EndpointKind::kReader)));
}

Result<dds_requested_deadline_missed_status_t> ReaderEndpoint::DeadlineMissed() const {
  return GetStatus<dds_requested_deadline_missed_status_t>(
      handle(), dds_get_requested_deadline_missed_status,
      "dds_get_requested_deadline_missed_status", topic_name_);
}

Result<dds_liveliness_changed_status_t> ReaderEndpoint::Liveliness() const {
  return GetStatus<dds_liveliness_changed_status_t>(handle(), dds_get_liveliness_changed_status,
                                                    "dds_get_liveliness_changed_status",
                                                    topic_name_);
}

Result<dds_subscription_matched_status_t> ReaderEndpoint::Matched() const {
  return GetStatus<dds_subscription_matched_status_t>(handle(), dds_get_subscription_matched_status,
                                                      "dds_get_subscription_matched_status",
                                                      topic_name_);
}

Result<dds_requested_incompatible_qos_status_t> ReaderEndpoint::IncompatibleQos() const {
  return GetStatus<dds_requested_incompatible_qos_status_t>(
      handle(), dds_get_requested_incompatible_qos_status,
      "dds_get_requested_incompatible_qos_status", topic_name_);
}

Status ReaderEndpoint::WaitForMatched(std::uint32_t writers,
                                      std::chrono::milliseconds timeout) const {
  auto count = [this]() -> Result<std::uint32_t> {
    const auto matched = Matched();
    if (!matched.ok()) return matched.status();
    return matched->current_count;
  };
  return PollUntilMatched(count, writers, timeout, "waiting for matching writers", topic_name_);
}

WriterEndpoint::WriterEndpoint(const Participant& participant,
                               const dds_topic_descriptor_t* descriptor, const char* topic_name,
                               const Qos& qos, WriterEvents events)
    : topic_name_(topic_name),
      events_(std::make_unique<WriterEvents>(std::move(events))),
      topic_(CreateTopicEntity(participant, descriptor, topic_name)) {
  const Listener listener = Listener::ForWriter(events_.get());
  const dds_entity_t writer =
      dds_create_writer(participant.handle(), topic_.get(), qos.get(), listener.get());
  writer_ =
      Entity(ThrowIfError(writer, fmt::format("cannot create a DDS writer for '{}'", topic_name),
                          CreationAdvice(writer, participant, topic_name, EndpointKind::kWriter)));
}

Status WriterEndpoint::Write(const void* sample) const {
  return Status(dds_write(handle(), sample), "dds_write", topic_name_);
}

Result<dds_publication_matched_status_t> WriterEndpoint::Matched() const {
  return GetStatus<dds_publication_matched_status_t>(handle(), dds_get_publication_matched_status,
                                                     "dds_get_publication_matched_status",
                                                     topic_name_);
}

Result<dds_offered_deadline_missed_status_t> WriterEndpoint::DeadlineMissed() const {
  return GetStatus<dds_offered_deadline_missed_status_t>(
      handle(), dds_get_offered_deadline_missed_status, "dds_get_offered_deadline_missed_status",
      topic_name_);
}

Result<dds_offered_incompatible_qos_status_t> WriterEndpoint::IncompatibleQos() const {
  return GetStatus<dds_offered_incompatible_qos_status_t>(
      handle(), dds_get_offered_incompatible_qos_status, "dds_get_offered_incompatible_qos_status",
      topic_name_);
}

Status WriterEndpoint::WaitForMatched(std::uint32_t readers,
                                      std::chrono::milliseconds timeout) const {
  auto count = [this]() -> Result<std::uint32_t> {
    const auto matched = Matched();
    if (!matched.ok()) return matched.status();
    return matched->current_count;
  };
  return PollUntilMatched(count, readers, timeout, "waiting for matching readers", topic_name_);
}

Status WriterEndpoint::WaitForAcks(std::chrono::milliseconds timeout) const {
  return Status(dds_wait_for_acks(handle(), DDS_MSECS(timeout.count())), "dds_wait_for_acks",
                topic_name_);
}

}  // namespace handpick::dds
