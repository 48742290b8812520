#include "shared/dds/wait_set.h"

#include <fmt/format.h>

namespace handpick::dds {

GuardCondition::GuardCondition(const Participant& participant)
    : entity_(ThrowIfError(dds_create_guardcondition(participant.handle()),
                           "cannot create a DDS guard condition",
                           "the participant is no longer valid")) {}

Status GuardCondition::Trigger() const {
  return Status(dds_set_guardcondition(handle(), true), "dds_set_guardcondition");
}

Status GuardCondition::Reset() const {
  return Status(dds_set_guardcondition(handle(), false), "dds_set_guardcondition");
}

WaitSet::WaitSet(const Participant& participant, std::size_t max_triggers)
    : waitset_(ThrowIfError(dds_create_waitset(participant.handle()), "cannot create a DDS waitset",
                            "the participant is no longer valid")),
      triggered_(std::max<std::size_t>(max_triggers, 1)) {}

WaitSet::~WaitSet() {
  // Detach first: a read condition deleted while attached would leave a dangling trigger.
  for (dds_entity_t condition : read_conditions_) {
    dds_waitset_detach(waitset_.get(), condition);
    dds_delete(condition);
  }
}

void WaitSet::Attach(dds_entity_t entity, WaitToken token, const char* what) {
  ThrowIfError(dds_waitset_attach(waitset_.get(), entity, token),
               fmt::format("cannot attach {} to a DDS waitset", what),
               "attach only entities of the waitset's participant, each once");
}

void WaitSet::AttachData(dds_entity_t reader, WaitToken token) {
  const dds_entity_t condition =
      ThrowIfError(dds_create_readcondition(reader, DDS_ANY_STATE),
                   "cannot create a DDS read condition", "pass the handle() of a live Reader");
  read_conditions_.push_back(condition);
  Attach(condition, token, "a read condition");
}

void WaitSet::AttachStatus(dds_entity_t entity, std::uint32_t status_mask, WaitToken token) {
  ThrowIfError(dds_set_status_mask(entity, status_mask), "cannot set a DDS status mask",
               "use status bits that apply to this entity (reader or writer)");
  Attach(entity, token, "an entity status");
}

void WaitSet::AttachGuard(const GuardCondition& guard, WaitToken token) {
  Attach(guard.handle(), token, "a guard condition");
}

Result<std::span<const WaitToken>> WaitSet::Wait(std::chrono::nanoseconds timeout) {
  const dds_return_t n = dds_waitset_wait(waitset_.get(), triggered_.data(), triggered_.size(),
                                          static_cast<dds_duration_t>(timeout.count()));
  if (n < 0) return Status(n, "dds_waitset_wait");
  const std::size_t reported = std::min(static_cast<std::size_t>(n), triggered_.size());
  return std::span<const WaitToken>(triggered_.data(), reported);
}

}  // namespace handpick::dds
