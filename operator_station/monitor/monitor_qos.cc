#include "operator_station/monitor/monitor_qos.h"

namespace handpick::monitor {

dds::Qos MonitorReaderQos(dds::Role role, bool with_history) {
  dds::Qos qos = dds::QosForWatcher(role);
  switch (role) {
    case dds::Role::kTarget:
    case dds::Role::kTelemetry:
      qos.KeepLast(kMonitorStreamDepth);
      break;
    case dds::Role::kCommand:
      // The role's resource limits bound KEEP_ALL; a monitor keeps the newest instead.
      qos.BestEffort().KeepLast(kMonitorStreamDepth).ResourceLimits(-1, -1, -1);
      break;
    case dds::Role::kStatus:
    case dds::Role::kEvent:
      if (!with_history) qos.Volatile();
      break;
  }
  return qos;
}

}  // namespace handpick::monitor
