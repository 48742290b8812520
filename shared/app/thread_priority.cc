#include "shared/app/thread_priority.h"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstring>
#include <string>

#include "shared/logging/logging.h"

namespace handpick::app {
namespace {

// What to do when the kernel refuses: the limit that allows it, where to set it.
std::string Remedy(int priority) {
  rlimit limit{};
  getrlimit(RLIMIT_RTPRIO, &limit);
  const std::string allowed =
      limit.rlim_cur == RLIM_INFINITY ? "any" : "up to " + std::to_string(limit.rlim_cur);
  return "this process may use real-time priorities " + allowed +
         "; run it as the installed service (LimitRTPRIO=" + std::to_string(priority) +
         "), or give the user 'rtprio " + std::to_string(priority) +
         "' in /etc/security/limits.d/, or leave --realtime-priority at 0";
}

}  // namespace

void AddRealtimePriorityFlag(CLI::App& app, int& priority) {
  app.add_option("--realtime-priority", priority,
                 "Run the control path (and DDS's receive threads) in the real-time class "
                 "SCHED_FIFO at this priority, so monitors, recorders and browsers on the same "
                 "cores never delay it (the installed services use " +
                     std::to_string(kServiceRealtimePriority) +
                     "); 0 = the ordinary class. Needs RLIMIT_RTPRIO or CAP_SYS_NICE: without "
                     "them the program warns and runs in the ordinary class")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
}

void EnterRealtimeClass(int priority, std::string_view component) {
  if (priority <= 0) return;
  sched_param param{};
  param.sched_priority = priority;
  const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (error == 0) {
    logging::Get(component)->info("control path in the real-time class (SCHED_FIFO {})", priority);
    return;
  }
  logging::Get(component)->warn(
      "could not enter the real-time class (SCHED_FIFO {}): {}; {}. Running in the ordinary "
      "class: monitors and browsers on the same cores can delay the control path",
      priority, std::strerror(error), Remedy(priority));
}

void LeaveRealtimeClass() {
  int policy = SCHED_OTHER;
  sched_param param{};
  if (pthread_getschedparam(pthread_self(), &policy, &param) != 0 || policy == SCHED_OTHER) return;
  param.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);  // lowering is always allowed
}

void ServeWatchersLast() {
  LeaveRealtimeClass();
  // On Linux a nice value set with the thread's id applies to that thread alone.
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kWatcherNice);
}

}  // namespace handpick::app
