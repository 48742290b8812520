// The real-time class of the control path: entered by the calling thread, inherited by the
// threads it starts, left by the threads that serve people, and refused without the right
// without stopping the program. Each case runs in a child process, so the class never leaks
// into the test runner. Last, the benches' spinners that keep the CPUs awake.
#include "shared/app/thread_priority.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/realtime_class.h"

namespace handpick::app {
namespace {

constexpr int kPriority = 40;

struct Scheduling {
  int policy = -1;
  int priority = -1;
};

Scheduling ThisThread() {
  Scheduling s;
  sched_param param{};
  pthread_getschedparam(pthread_self(), &s.policy, &param);
  s.priority = param.sched_priority;
  return s;
}

// Runs `child` in a forked process; its return value is the exit code (0 = every check held;
// a failed check prints what and returns non-zero).
int InChild(const std::function<int()>& child) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) _exit(child());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

int Expect(bool held, const char* what) {
  if (!held) std::fprintf(stderr, "check failed: %s\n", what);
  return held ? 0 : 1;
}

TEST(ThreadPriorityTest, ZeroLeavesTheOrdinaryClass) {
  EXPECT_EQ(InChild([] {
              EnterRealtimeClass(0, "test");
              return Expect(ThisThread().policy == SCHED_OTHER, "priority 0 keeps SCHED_OTHER");
            }),
            0);
}

TEST(ThreadPriorityTest, ThreadsStartedAfterwardsInheritTheClassAndPeopleServingOnesLeaveIt) {
  if (!handpick::testing::MayEnterRealtime(kPriority))
    GTEST_SKIP() << "this process may not use SCHED_FIFO " << kPriority
                 << " (needs root, CAP_SYS_NICE or RLIMIT_RTPRIO)";
  EXPECT_EQ(InChild([] {
              EnterRealtimeClass(kPriority, "test");
              const Scheduling main = ThisThread();
              int failures = Expect(main.policy == SCHED_FIFO && main.priority == kPriority,
                                    "the calling thread is SCHED_FIFO 40");
              Scheduling started, left;
              std::thread([&] {
                started = ThisThread();
                LeaveRealtimeClass();
                left = ThisThread();
              }).join();
              failures += Expect(started.policy == SCHED_FIFO && started.priority == kPriority,
                                 "a thread started afterwards inherits SCHED_FIFO 40");
              failures += Expect(left.policy == SCHED_OTHER, "LeaveRealtimeClass: SCHED_OTHER");
              failures += Expect(ThisThread().policy == SCHED_FIFO,
                                 "leaving in one thread leaves the others in the class");
              return failures;
            }),
            0);
}

TEST(ThreadPriorityTest, WithoutTheRightTheProgramRunsOnInTheOrdinaryClass) {
  EXPECT_EQ(InChild([] {
              const rlimit none{0, 0};
              setrlimit(RLIMIT_RTPRIO, &none);
              // root ignores the limit: become nobody, as an unprivileged user would run it
              if (geteuid() == 0 && setuid(65534) != 0) return 2;
              EnterRealtimeClass(kPriority, "test");
              return Expect(ThisThread().policy == SCHED_OTHER,
                            "refused: the thread stays SCHED_OTHER and the call returns");
            }),
            0);
}

TEST(ThreadPriorityTest, TheWatchersRelayRunsLastAndAloneAtItsNiceValue) {
  EXPECT_EQ(InChild([] {
              EnterRealtimeClass(handpick::testing::MayEnterRealtime(kPriority) ? kPriority : 0,
                                 "test");
              const Scheduling main = ThisThread();
              Scheduling relay;
              int relay_nice = 0;
              std::thread([&] {
                ServeWatchersLast();
                relay = ThisThread();
                relay_nice = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
              }).join();
              int failures = Expect(relay.policy == SCHED_OTHER, "the relay: SCHED_OTHER");
              failures += Expect(relay_nice == kWatcherNice, "the relay: nice kWatcherNice");
              failures += Expect(getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())) == 0,
                                 "the calling thread keeps nice 0");
              failures += Expect(ThisThread().policy == main.policy, "and its class");
              return failures;
            }),
            0);
}

TEST(ThreadPriorityTest, LeavingIsANoOpInTheOrdinaryClass) {
  EXPECT_EQ(InChild([] {
              LeaveRealtimeClass();
              return Expect(ThisThread().policy == SCHED_OTHER, "still SCHED_OTHER");
            }),
            0);
}

// The threads of this process in SCHED_IDLE, each with the one CPU it may run on (-1: several).
std::vector<int> IdleThreadsCpus() {
  std::vector<int> cpus;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    const pid_t tid = std::stoi(task.path().filename().string());
    if (sched_getscheduler(tid) != SCHED_IDLE) continue;
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    sched_getaffinity(tid, sizeof(allowed), &allowed);
    int only = -1;
    if (CPU_COUNT(&allowed) == 1) {
      while (!CPU_ISSET(++only, &allowed)) {
      }
    }
    cpus.push_back(only);
  }
  return cpus;
}

TEST(AwakeCpusTest, OneIdleClassSpinnerPinnedToEachAllowedCpuWhileItLives) {
  EXPECT_EQ(InChild([] {
              cpu_set_t allowed;
              sched_getaffinity(0, sizeof(allowed), &allowed);
              const int cpus = CPU_COUNT(&allowed);
              std::vector<int> seen;
              {
                handpick::testing::AwakeCpus awake;
                // The spinners move themselves into the class: wait for them, up to 10 s.
                for (int i = 0; i < 1000 && IdleThreadsCpus().size() < std::size_t(cpus); ++i)
                  std::this_thread::sleep_for(std::chrono::milliseconds(10));
                seen = IdleThreadsCpus();
              }
              const std::set<int> distinct(seen.begin(), seen.end());
              int failures = Expect(seen.size() == std::size_t(cpus), "a spinner per CPU");
              failures += Expect(distinct.size() == seen.size() && !distinct.contains(-1),
                                 "each pinned to a CPU of its own");
              failures += Expect(ThisThread().policy == SCHED_OTHER, "the caller's class kept");
              failures += Expect(IdleThreadsCpus().empty(), "gone once it is destroyed");
              return failures;
            }),
            0);
}

}  // namespace
}  // namespace handpick::app
