// The real-time class in tests and benches: whether this machine lets a process use it, and the
// benches' flag for the priority they pass to the programs they start.
#pragma once

#include <pthread.h>
#include <sched.h>

#include <CLI/CLI.hpp>
#include <thread>

namespace handpick::testing {

// True when a thread of this process may enter SCHED_FIFO at `priority` (root, CAP_SYS_NICE or
// RLIMIT_RTPRIO). Probed on a thread of its own, so the caller's class never changes.
inline bool MayEnterRealtime(int priority) {
  bool allowed = false;
  std::thread([&] {
    sched_param param{};
    param.sched_priority = priority;
    allowed = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
  }).join();
  return allowed;
}

// --realtime-priority of a bench: robot_server's and operator_station's, default `priority`.
inline void AddProgramsRealtimePriorityFlag(CLI::App& app, int& priority) {
  app.add_option("--realtime-priority", priority,
                 "robot_server's and operator_station's --realtime-priority, as the installed "
                 "services run them; 0 = the ordinary class")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
}

}  // namespace handpick::testing
