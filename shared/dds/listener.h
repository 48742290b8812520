// Listener callbacks for readers and writers. Cyclone calls them on its own threads while it
// holds internal locks: a callback must not block, must not call back into that entity for
// long, and should only record (an atomic, a try-locked flag) and return.
#pragma once

#include <dds/dds.h>

#include <functional>

namespace handpick::dds {

struct ReaderEvents {
  // The reader's deadline passed with no new sample for an instance (repeats each period).
  std::function<void(const dds_requested_deadline_missed_status_t&)> deadline_missed;
  // A matched writer became alive or not alive (lease expired, process killed).
  std::function<void(const dds_liveliness_changed_status_t&)> liveliness_changed;
  // A writer matched or unmatched.
  std::function<void(const dds_subscription_matched_status_t&)> subscription_matched;
  // A writer was found whose QoS offers less than this reader requests (it will not match).
  std::function<void(const dds_requested_incompatible_qos_status_t&)> incompatible_qos;
  // Samples arrived (prefer a WaitSet for taking them; see WaitSet).
  std::function<void()> data_available;

  bool empty() const {
    return !deadline_missed && !liveliness_changed && !subscription_matched && !incompatible_qos &&
           !data_available;
  }
};

struct WriterEvents {
  std::function<void(const dds_publication_matched_status_t&)> publication_matched;
  // This writer failed to write within its offered deadline.
  std::function<void(const dds_offered_deadline_missed_status_t&)> deadline_missed;
  // This writer's liveliness lapsed (only with manual liveliness kinds).
  std::function<void(const dds_liveliness_lost_status_t&)> liveliness_lost;
  // A reader was found that requests more than this writer offers (it will not match).
  std::function<void(const dds_offered_incompatible_qos_status_t&)> incompatible_qos;

  bool empty() const {
    return !publication_matched && !deadline_missed && !liveliness_lost && !incompatible_qos;
  }
};

// An owned dds_listener_t bound to callbacks that must outlive the entity it is set on.
class Listener {
 public:
  // `events` is kept by pointer; returns an empty listener (get() == nullptr) when no
  // callback is set, so Cyclone keeps its defaults.
  static Listener ForReader(const ReaderEvents* events);
  static Listener ForWriter(const WriterEvents* events);

  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;
  Listener(Listener&& other) noexcept;
  Listener& operator=(Listener&&) = delete;

  const dds_listener_t* get() const { return listener_; }

 private:
  explicit Listener(dds_listener_t* listener) : listener_(listener) {}
  dds_listener_t* listener_;
};

}  // namespace handpick::dds
