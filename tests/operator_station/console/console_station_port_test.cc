// operator_station and its console port: a busy default port turns the console off and the
// station carries on; an explicitly requested busy port is a usage error (exit 2).
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "operator_station/console/console_options.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;

// Listens on 127.0.0.1:`port` (0 = any) while alive; port() is the bound port, 0 if the bind
// failed (someone else holds it).
class HeldPort {
 public:
  explicit HeldPort(int port) : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    socklen_t length = sizeof address;
    if (bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
        listen(fd_, 1) == 0 &&
        getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
      port_ = ntohs(address.sin_port);
    }
  }
  ~HeldPort() { close(fd_); }
  int port() const { return port_; }

 private:
  int fd_;
  int port_ = 0;
};

TEST(ConsoleStationPortTest, BusyDefaultPortLeavesTheStationRunning) {
  // Either this test or someone else holds the default port: both make it busy.
  const HeldPort held(console::kDefaultConsolePort);
  auto station =
      StartStation(testing::TestDomain(0), "console-port", {"--duration", "2", "--json"});
  const auto summary = ReadJsonLine(*station, 60s);
  EXPECT_TRUE(summary) << "the station did not finish its session: " << station->output();
  EXPECT_EQ(station->WaitForExit(30s), 0);
}

TEST(ConsoleStationPortTest, BusyExplicitPortIsAUsageError) {
  const HeldPort held(0);
  ASSERT_NE(held.port(), 0);
  auto station = StartStation(testing::TestDomain(1), "console-port",
                              {"--duration", "20", "--console-port", std::to_string(held.port())});
  EXPECT_EQ(station->WaitForExit(30s), 2);
}

TEST(ConsoleStationPortTest, PortZeroTurnsTheConsoleOff) {
  auto station = StartStation(testing::TestDomain(2), "console-port",
                              {"--duration", "1", "--json", "--console-port", "0"});
  EXPECT_TRUE(ReadJsonLine(*station, 60s));
  EXPECT_EQ(station->WaitForExit(30s), 0);
}

}  // namespace
}  // namespace handpick::system_testing
