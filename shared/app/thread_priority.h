// The control path's threads against everything else on the same cores. With monitors, a
// recorder or a browser beside them, the hand -> servo path waits its turn in the ordinary
// scheduler (20 monitors raised the end-to-end p99 x3.4 on 2 cores); in the real-time class
// (SCHED_FIFO) it runs as soon as its data arrives.
#pragma once

#include <string_view>

#include "shared/app/cli_fwd.h"

namespace handpick::app {

// The priority the installed services run at (deploy/systemd: --realtime-priority and
// LimitRTPRIO), under the kernel's interrupt threads (50) and above every ordinary process.
inline constexpr int kServiceRealtimePriority = 40;

// Adds --realtime-priority N (1-99; 0, the default, keeps the ordinary class).
void AddRealtimePriorityFlag(CLI::App& app, int& priority);

// Puts the calling thread into SCHED_FIFO at `priority` (0: does nothing). Threads it starts
// afterwards inherit the class, so call it before the DDS participant exists: Cyclone's
// receive threads are on the path from the socket to the servo goal. Logs what it did, or why
// it could not and what to do, on `component`'s logger; never fails the program, which then runs as
// before.
void EnterRealtimeClass(int priority, std::string_view component);

// Returns the calling thread to the ordinary class. For threads that serve people rather than
// the control path (web pages, log writers), so that a long page never holds a core at a
// real-time priority. A no-op in a process that never entered it.
void LeaveRealtimeClass();

// The nice value of threads that copy streams for watchers (dds::WatchedWriter).
inline constexpr int kWatcherNice = 10;

// For the thread that sends the watchers' copies: the ordinary class at kWatcherNice, so the
// copies go out when the control path and the services beside it have had the core (on the
// 2-core bench that measured better than the ordinary nice 0 or one real-time step below).
void ServeWatchersLast();

}  // namespace handpick::app
