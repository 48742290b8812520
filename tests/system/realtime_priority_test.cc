// --realtime-priority across the real programs: the class reaches Cyclone's receive threads
// (they are on the path from the socket to the servo goal, and Cyclone starts them when the
// participant is created), the station's console threads leave it, and the threads copying
// streams for watchers run last.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "shared/app/thread_priority.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/realtime_class.h"
#include "tests/support/system_launch.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::TestDomain;

constexpr int kPriority = 40;

struct ThreadClass {
  std::string name;
  int policy = -1;
  int priority = -1;
  int nice = 0;
};

// Every thread of `pid`: its name (comm) and scheduling class.
std::vector<ThreadClass> ThreadsOf(pid_t pid) {
  std::vector<ThreadClass> threads;
  const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
  std::error_code error;
  for (const auto& task : std::filesystem::directory_iterator(tasks, error)) {
    ThreadClass t;
    std::ifstream(task.path() / "comm") >> t.name;
    const pid_t tid = std::stoi(task.path().filename().string());
    t.policy = sched_getscheduler(tid);
    sched_param param{};
    if (sched_getparam(tid, &param) == 0) t.priority = param.sched_priority;
    t.nice = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    threads.push_back(t);
  }
  return threads;
}

bool IsReceiveThread(const ThreadClass& t) {
  return t.name == "recv" || t.name == "recvUC" || t.name == "recvMC";
}

// The threads of `pid` once Cyclone's receive threads exist (the participant is up).
std::vector<ThreadClass> ThreadsOnceDdsIsUp(pid_t pid) {
  for (const auto deadline = std::chrono::steady_clock::now() + 30s;
       std::chrono::steady_clock::now() < deadline; std::this_thread::sleep_for(100ms)) {
    const auto threads = ThreadsOf(pid);
    if (std::any_of(threads.begin(), threads.end(), IsReceiveThread)) return threads;
  }
  return {};
}

std::string Describe(const std::vector<ThreadClass>& threads) {
  std::string text;
  for (const auto& t : threads)
    text +=
        t.name + (t.policy == SCHED_FIFO ? " FIFO " + std::to_string(t.priority) : " OTHER") + "; ";
  return text;
}

// The threads sending the watchers' copies (dds::WatchedWriter): `expected` of them, each in
// the ordinary class at app::kWatcherNice.
void ExpectWatcherCopiesServedLast(const std::vector<ThreadClass>& threads, int expected) {
  int found = 0;
  for (const auto& t : threads) {
    if (t.name != "watcher-copy") continue;
    ++found;
    EXPECT_EQ(t.policy, SCHED_OTHER) << Describe(threads);
    EXPECT_EQ(t.nice, app::kWatcherNice) << t.name;
  }
  EXPECT_EQ(found, expected) << Describe(threads);
}

class RealtimePriorityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!handpick::testing::MayEnterRealtime(kPriority))
      GTEST_SKIP() << "this machine does not let the test's programs use SCHED_FIFO " << kPriority
                   << " (needs root, CAP_SYS_NICE or RLIMIT_RTPRIO)";
  }
};

TEST_F(RealtimePriorityTest, TheRobotsDdsReceiveThreadsRunInTheRealtimeClass) {
  auto robot = StartRobot(TestDomain(0), "rt-arm", {"--realtime-priority", "40"});
  const auto threads = ThreadsOnceDdsIsUp(robot->pid());
  ASSERT_FALSE(threads.empty()) << "robot_server's DDS never came up: " << robot->output();
  int receive = 0;
  for (const auto& t : threads) {
    if (!IsReceiveThread(t)) continue;
    ++receive;
    EXPECT_EQ(t.policy, SCHED_FIFO) << Describe(threads);
    EXPECT_EQ(t.priority, kPriority) << Describe(threads);
  }
  EXPECT_GT(receive, 0);
  ExpectWatcherCopiesServedLast(threads, 1);  // joint states
  // The harvest log's writer left the class: SQLite's commits are not on the control path.
  EXPECT_TRUE(std::any_of(threads.begin(), threads.end(), [](const ThreadClass& t) {
    return t.policy == SCHED_OTHER;
  })) << Describe(threads);
  Stop(*robot, 15s);
}

TEST_F(RealtimePriorityTest, TheStationsConsoleThreadsLeaveTheClassAndItsReceiveThreadsKeepIt) {
  auto robot = StartRobot(TestDomain(1), "rt-arm-2");
  auto station = StartStation(TestDomain(1), "rt-arm-2",
                              {"--realtime-priority", "40", "--console-port",
                               std::to_string(FreePort()), "--duration", "20"});
  auto threads = ThreadsOnceDdsIsUp(station->pid());
  ASSERT_FALSE(threads.empty()) << "operator_station's DDS never came up: " << station->output();
  std::this_thread::sleep_for(1s);  // the console starts after DDS
  threads = ThreadsOf(station->pid());
  int ordinary = 0;
  for (const auto& t : threads) {
    if (IsReceiveThread(t)) {
      EXPECT_EQ(t.policy, SCHED_FIFO) << Describe(threads);
    }
    if (t.policy == SCHED_OTHER) ++ordinary;
  }
  // The console's web server and its push thread.
  EXPECT_GE(ordinary, 2) << Describe(threads);
  ExpectWatcherCopiesServedLast(threads, 2);  // targets and hand frames
  Stop(*station, 15s);
  Stop(*robot, 15s);
}

}  // namespace
}  // namespace handpick::system_testing
