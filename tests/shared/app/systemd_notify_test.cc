// shared/app/systemd_notify.h against a real AF_UNIX datagram socket standing in for systemd:
// READY=1, the watchdog keep-alive at half its interval, the abstract namespace, and the
// disabled cases (no NOTIFY_SOCKET, no watchdog, systemd gone).
#include "shared/app/systemd_notify.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <optional>
#include <string>

namespace {

using handpick::app::NotifyStatus;
using handpick::app::SystemdNotifier;

// A bound datagram socket, like the one systemd passes in NOTIFY_SOCKET.
class FakeSystemd {
 public:
  explicit FakeSystemd(const std::string& name) : name_(name) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::memcpy(address.sun_path, name.data(), name.size());
    if (name[0] == '@') address.sun_path[0] = '\0';
    const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + name.size());
    if (name[0] != '@') unlink(name.c_str());
    bound_ = bind(fd_, reinterpret_cast<sockaddr*>(&address), length) == 0;
  }
  ~FakeSystemd() {
    close(fd_);
    if (name_[0] != '@') unlink(name_.c_str());
  }
  bool bound() const { return bound_; }
  // The next datagram received, or nullopt when none is waiting.
  std::optional<std::string> Receive() {
    char buffer[256];
    const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
    if (n < 0) return std::nullopt;
    return std::string(buffer, n);
  }

 private:
  std::string name_;
  int fd_ = -1;
  bool bound_ = false;
};

std::string SocketPath() { return "/tmp/handpick-notify-" + std::to_string(getpid()); }

TEST(SystemdNotifierTest, ReadyAndStoppingReachTheSocket) {
  FakeSystemd systemd(SocketPath());
  ASSERT_TRUE(systemd.bound());
  SystemdNotifier notifier(SocketPath(), 0);
  ASSERT_TRUE(notifier.enabled());
  EXPECT_EQ(notifier.Ready(), NotifyStatus::kSent);
  EXPECT_EQ(systemd.Receive(), "READY=1");
  EXPECT_EQ(notifier.Stopping(), NotifyStatus::kSent);
  EXPECT_EQ(systemd.Receive(), "STOPPING=1");
}

TEST(SystemdNotifierTest, WatchdogKeepAliveEveryHalfInterval) {
  FakeSystemd systemd(SocketPath());
  SystemdNotifier notifier(SocketPath(), 2'000'000);  // WatchdogSec=2s
  const std::int64_t t0 = 5'000'000;
  EXPECT_EQ(notifier.PetWatchdogIfDue(t0), NotifyStatus::kSent);
  EXPECT_EQ(systemd.Receive(), "WATCHDOG=1");
  EXPECT_EQ(notifier.PetWatchdogIfDue(t0 + 999'999), NotifyStatus::kNotDue);
  EXPECT_EQ(systemd.Receive(), std::nullopt);
  EXPECT_EQ(notifier.PetWatchdogIfDue(t0 + 1'000'000), NotifyStatus::kSent);
  EXPECT_EQ(systemd.Receive(), "WATCHDOG=1");
}

TEST(SystemdNotifierTest, AbstractNamespaceSocket) {
  const std::string name = "@handpick-notify-" + std::to_string(getpid());
  FakeSystemd systemd(name);
  ASSERT_TRUE(systemd.bound());
  SystemdNotifier notifier(name, 0);
  EXPECT_EQ(notifier.Ready(), NotifyStatus::kSent);
  EXPECT_EQ(systemd.Receive(), "READY=1");
}

TEST(SystemdNotifierTest, WithoutNotifySocketEverythingIsDisabled) {
  SystemdNotifier notifier("", 2'000'000);
  EXPECT_FALSE(notifier.enabled());
  EXPECT_EQ(notifier.Ready(), NotifyStatus::kDisabled);
  EXPECT_EQ(notifier.PetWatchdogIfDue(0), NotifyStatus::kDisabled);
}

TEST(SystemdNotifierTest, WithoutWatchdogIntervalKeepAliveIsDisabled) {
  FakeSystemd systemd(SocketPath());
  SystemdNotifier notifier(SocketPath(), 0);
  EXPECT_EQ(notifier.PetWatchdogIfDue(0), NotifyStatus::kDisabled);
  EXPECT_EQ(systemd.Receive(), std::nullopt);
}

TEST(SystemdNotifierTest, GoneSystemdIsAFailureNotACrash) {
  SystemdNotifier notifier("/tmp/handpick-notify-nobody-listens", 1'000'000);
  EXPECT_EQ(notifier.Ready(), NotifyStatus::kFailed);
  EXPECT_EQ(notifier.PetWatchdogIfDue(0), NotifyStatus::kFailed);
}

TEST(SystemdNotifierTest, FromEnvironmentIgnoresAWatchdogMeantForAnotherProcess) {
  FakeSystemd systemd(SocketPath());
  setenv("NOTIFY_SOCKET", SocketPath().c_str(), 1);
  setenv("WATCHDOG_USEC", "3000000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  EXPECT_EQ(SystemdNotifier::FromEnvironment().watchdog_interval_us(), 3'000'000);
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);
  EXPECT_EQ(SystemdNotifier::FromEnvironment().watchdog_interval_us(), 0);
  unsetenv("WATCHDOG_PID");
  unsetenv("WATCHDOG_USEC");
  unsetenv("NOTIFY_SOCKET");
}

}  // namespace
