// SIGINT/SIGTERM as a flag the monitor's loops poll between waits (they wait ≤ 100 ms).
#pragma once

namespace handpick::monitor {

// Installs handlers for SIGINT and SIGTERM that set the stop flag (start-up).
void InstallStopSignals();
// True once SIGINT or SIGTERM arrived (async-signal-safe flag).
bool StopRequested();

}  // namespace handpick::monitor
