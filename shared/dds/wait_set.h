// Blocking until data, a status change or a wake-up arrives, with a timeout. One WaitSet
// per waiting thread; attach everything at start-up, then Wait() in the loop (no allocation).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shared/dds/entity.h"
#include "shared/dds/participant.h"
#include "shared/dds/status.h"

namespace handpick::dds {

// A caller-chosen value identifying what woke a Wait().
using WaitToken = std::intptr_t;

// A condition another thread sets to wake a waiting loop (shutdown, new work).
class GuardCondition {
 public:
  explicit GuardCondition(const Participant& participant);

  Status Trigger() const;
  Status Reset() const;
  dds_entity_t handle() const { return entity_.get(); }

 private:
  Entity entity_;
};

class WaitSet {
 public:
  // `max_triggers`: most conditions reported by one Wait(). Throws DdsError.
  explicit WaitSet(const Participant& participant, std::size_t max_triggers = 8);
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  // Wakes while `reader` (any Reader<T>::handle()) holds samples or data-less notices.
  // The condition belongs to this WaitSet and is deleted with it (start-up; throws DdsError).
  void AttachData(dds_entity_t reader, WaitToken token);
  // Wakes when one of `status_mask` (DDS_REQUESTED_DEADLINE_MISSED_STATUS,
  // DDS_LIVELINESS_CHANGED_STATUS, ...) changes on `entity`; reading that status through the
  // Reader/Writer getter resets it. A status also handled by a listener never wakes a WaitSet.
  void AttachStatus(dds_entity_t entity, std::uint32_t status_mask, WaitToken token);
  void AttachGuard(const GuardCondition& guard, WaitToken token);

  // Waits up to `timeout`; returns the tokens of what triggered (empty on timeout).
  Result<std::span<const WaitToken>> Wait(std::chrono::nanoseconds timeout);

 private:
  void Attach(dds_entity_t entity, WaitToken token, const char* what);

  Entity waitset_;
  std::vector<dds_entity_t> read_conditions_;
  std::vector<WaitToken> triggered_;
};

}  // namespace handpick::dds
