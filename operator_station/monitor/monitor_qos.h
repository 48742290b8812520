// Reader QoS of a passive monitor: each matches the publishers of its role (a reader may ask
// for less than a writer offers) but never slows them down, and keeps enough history to
// follow a stream between two takes.
#pragma once

#include <cstdint>

#include "shared/dds/qos.h"

namespace handpick::monitor {

// Samples kept per robot for streams (targets, telemetry, commands) between two takes.
inline constexpr std::int32_t kMonitorStreamDepth = 256;

// `role`'s QoS adapted for a monitor reader:
// - target, telemetry, command: best-effort, KEEP_LAST kMonitorStreamDepth (a reliable
//   KEEP_ALL command reader would make the station's Write() block while the monitor lags);
// - status, event: the role's own QoS (reliable transient-local: a late monitor gets history).
// `with_history = false` makes status/event volatile, for counting only what happens while
// the monitor runs (stats).
dds::Qos MonitorReaderQos(dds::Role role, bool with_history = true);

}  // namespace handpick::monitor
