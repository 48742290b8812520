#include "operator_station/monitor/stop_signal.h"

#include <csignal>

namespace handpick::monitor {
namespace {

volatile std::sig_atomic_t g_stop = 0;

void OnStopSignal(int /*signal*/) { g_stop = 1; }

}  // namespace

void InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

bool StopRequested() { return g_stop != 0; }

}  // namespace handpick::monitor
