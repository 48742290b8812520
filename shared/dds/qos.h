// QoS for each role of the handpick wire contract, and a small owning builder over
// dds_qos_t. Readers and writers of one role must use the same role QoS (built from the same
// RoleTiming) or they do not match: a writer must offer at least what a reader requests.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>

namespace handpick::dds {

// What a topic carries decides how it is delivered (see shared/dds/README.md for the why).
enum class Role {
  // TargetPose: best-effort, KEEP_LAST 1, deadline, automatic liveliness with a short lease.
  kTarget,
  // OperatorCommand, GestureEvent: reliable, KEEP_ALL, bounded queue, volatile.
  kCommand,
  // RobotStatus: reliable, transient-local, KEEP_LAST 1 per robot (a late monitor sees state).
  kStatus,
  // HarvestEvent, Fault: reliable, transient-local, KEEP_LAST depth per robot (recent history).
  kEvent,
  // JointState, HandFrameSample: best-effort, KEEP_LAST 1, liveliness with a longer lease.
  kTelemetry,
};

// The role timings; defaults suit a 120 Hz hand stream and a 50 Hz control loop on Wi-Fi.
struct RoleTiming {
  // Longest silence of a target stream before the reader is told (a deadline miss).
  std::chrono::milliseconds target_deadline{100};
  // A target writer that stops asserting liveliness this long is declared not alive.
  std::chrono::milliseconds target_lease{200};
  // The same for telemetry writers (the robot as seen by a station or monitor).
  std::chrono::milliseconds telemetry_lease{1000};
  // A reliable writer blocks at most this long when the reader's queue is full, then
  // Write() returns DDS_RETCODE_TIMEOUT.
  std::chrono::milliseconds reliable_max_blocking{20};
  // Commands/gestures queued per robot before a writer blocks (KEEP_ALL resource limit).
  std::int32_t command_queue_depth = 256;
  // Harvest events and faults kept per robot for late joiners.
  std::int32_t event_history_depth = 32;
};

// An owned dds_qos_t with chainable setters; copyable.
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(const Qos& other);
  Qos& operator=(const Qos& other);
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;

  Qos& Reliable(std::chrono::nanoseconds max_blocking);
  Qos& BestEffort();
  Qos& KeepLast(std::int32_t depth);
  Qos& KeepAll();
  Qos& Volatile();
  Qos& TransientLocal();
  // What a transient-local writer keeps for late-joining readers: Cyclone serves late joiners
  // from the durability service's history (default KEEP_LAST 1), not the writer's own.
  Qos& DurabilityHistory(std::int32_t depth);
  Qos& Deadline(std::chrono::nanoseconds period);
  Qos& AutomaticLiveliness(std::chrono::nanoseconds lease);
  // Bounds the reader/writer history (-1 = unlimited for that field).
  Qos& ResourceLimits(std::int32_t max_samples, std::int32_t max_instances,
                      std::int32_t max_samples_per_instance);

  // The one partition this reader or writer is in (default: the unnamed partition "").
  Qos& Partition(const char* name);

  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// The QoS of `role` with `timing`, used for both readers and writers.
Qos QosFor(Role role, const RoleTiming& timing = {});

// The partition of the watchers' copies. The peer reads the target and telemetry streams
// (roles kTarget, kTelemetry) in the default partition; monitoring tools read a second copy,
// written here after the peer's and off the control thread (watched_writer.h), so the
// number of watchers never delays the control path.
inline constexpr const char* kWatcherPartition = "handpick.watchers";

// Whether watchers of `role`'s topics read the watchers' copy rather than the original.
constexpr bool WatchersReadACopy(Role role) {
  return role == Role::kTarget || role == Role::kTelemetry;
}

// QosFor(role) in the watchers' partition: the writer of the watchers' copy.
Qos WatcherQos(Role role, const RoleTiming& timing = {});

// What a watcher reads `role`'s topics with: the watchers' copy of targets and telemetry,
// the original of everything else.
Qos QosForWatcher(Role role, const RoleTiming& timing = {});

// Human-readable role name ("target", "command", ...), for logs.
const char* RoleName(Role role);

}  // namespace handpick::dds
