#include "shared/dds/qos.h"

#include <utility>

namespace handpick::dds {
namespace {

dds_duration_t ToDds(std::chrono::nanoseconds d) { return static_cast<dds_duration_t>(d.count()); }

Qos TargetQos(const RoleTiming& t) {
  Qos q;
  q.BestEffort()
      .KeepLast(1)
      .Volatile()
      .Deadline(t.target_deadline)
      .AutomaticLiveliness(t.target_lease);
  return q;
}

Qos CommandQos(const RoleTiming& t) {
  Qos q;
  q.Reliable(t.reliable_max_blocking)
      .KeepAll()
      .Volatile()
      .ResourceLimits(t.command_queue_depth, -1, t.command_queue_depth);
  return q;
}

Qos LatchedQos(const RoleTiming& t, std::int32_t depth) {
  Qos q;
  q.Reliable(t.reliable_max_blocking).KeepLast(depth).TransientLocal().DurabilityHistory(depth);
  return q;
}

Qos TelemetryQos(const RoleTiming& t) {
  Qos q;
  q.BestEffort().KeepLast(1).Volatile().AutomaticLiveliness(t.telemetry_lease);
  return q;
}

}  // namespace

Qos::Qos() : qos_(dds_create_qos()) {}
Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}
Qos::Qos(const Qos& other) : qos_(dds_create_qos()) { dds_copy_qos(qos_, other.qos_); }
Qos& Qos::operator=(const Qos& other) {
  if (this != &other) dds_copy_qos(qos_, other.qos_);
  return *this;
}
Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
Qos& Qos::operator=(Qos&& other) noexcept {
  std::swap(qos_, other.qos_);
  return *this;
}

Qos& Qos::Reliable(std::chrono::nanoseconds max_blocking) {
  dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, ToDds(max_blocking));
  return *this;
}
Qos& Qos::BestEffort() {
  dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
  return *this;
}
Qos& Qos::KeepLast(std::int32_t depth) {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}
Qos& Qos::KeepAll() {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  return *this;
}
Qos& Qos::Volatile() {
  dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
  return *this;
}
Qos& Qos::TransientLocal() {
  dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
  return *this;
}

Qos& Qos::DurabilityHistory(std::int32_t depth) {
  dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return *this;
}
Qos& Qos::Deadline(std::chrono::nanoseconds period) {
  dds_qset_deadline(qos_, ToDds(period));
  return *this;
}
Qos& Qos::AutomaticLiveliness(std::chrono::nanoseconds lease) {
  dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, ToDds(lease));
  return *this;
}
Qos& Qos::ResourceLimits(std::int32_t max_samples, std::int32_t max_instances,
                         std::int32_t max_samples_per_instance) {
  dds_qset_resource_limits(qos_, max_samples, max_instances, max_samples_per_instance);
  return *this;
}

Qos& Qos::Partition(const char* name) {
  dds_qset_partition1(qos_, name);
  return *this;
}

Qos WatcherQos(Role role, const RoleTiming& timing) {
  Qos q = QosFor(role, timing);
  q.Partition(kWatcherPartition);
  return q;
}

Qos QosForWatcher(Role role, const RoleTiming& timing) {
  return WatchersReadACopy(role) ? WatcherQos(role, timing) : QosFor(role, timing);
}

Qos QosFor(Role role, const RoleTiming& timing) {
  switch (role) {
    case Role::kTarget:
      return TargetQos(timing);
    case Role::kCommand:
      return CommandQos(timing);
    case Role::kStatus:
      return LatchedQos(timing, 1);
    case Role::kEvent:
      return LatchedQos(timing, timing.event_history_depth);
    case Role::kTelemetry:
      return TelemetryQos(timing);
  }
  return Qos();
}

const char* RoleName(Role role) {
  switch (role) {
    case Role::kTarget:
      return "target";
    case Role::kCommand:
      return "command";
    case Role::kStatus:
      return "status";
    case Role::kEvent:
      return "event";
    case Role::kTelemetry:
      return "telemetry";
  }
  return "unknown";
}

}  // namespace handpick::dds
