// The real-time class in tests and benches: whether this machine lets a process use it, the
// benches' flag for the priority they pass to the programs they start, and CPUs kept awake.
#pragma once

#include <pthread.h>
#include <sched.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <thread>
#include <vector>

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

// While it lives, a thread on each CPU this process may use spins in SCHED_IDLE, so no CPU ever
// halts: any other thread takes it at once, and a real-time thread woken on it need not wait
// for a halted virtual CPU to be run again. On this 2-CPU VM about one bench run in four with
// idle CPUs had a p99 of several ms, none with the CPUs kept awake. The spinners take only what
// nothing else wants (SCHED_IDLE's weight is 3, against 1024 at nice 0).
class AwakeCpus {
 public:
  AwakeCpus() {
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    sched_getaffinity(0, sizeof(allowed), &allowed);
    try {
      for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
        if (CPU_ISSET(cpu, &allowed)) spinners_.emplace_back([this, cpu] { Spin(cpu); });
      }
    } catch (...) {
      StopAll();  // the ones already started, or their destruction would terminate
      throw;
    }
  }
  ~AwakeCpus() { StopAll(); }
  AwakeCpus(const AwakeCpus&) = delete;
  AwakeCpus& operator=(const AwakeCpus&) = delete;

 private:
  void Spin(int cpu) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    pthread_setaffinity_np(pthread_self(), sizeof(one), &one);
    sched_param param{};
    pthread_setschedparam(pthread_self(), SCHED_IDLE, &param);
    while (!stop_.load(std::memory_order_relaxed)) {
    }
  }
  void StopAll() {
    stop_.store(true, std::memory_order_relaxed);
    for (std::thread& spinner : spinners_) spinner.join();
  }

  std::atomic<bool> stop_{false};
  std::vector<std::thread> spinners_;
};

}  // namespace handpick::testing
