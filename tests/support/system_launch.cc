#include "tests/support/system_launch.h"

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <thread>

#include "shared/app/state_directory.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/built_program.h"

namespace handpick::system_testing {
namespace {

using handpick::testing::BuiltProgram;

using namespace std::chrono_literals;

std::unique_ptr<ChildProcess> Start(const std::string& program, std::vector<std::string> args,
                                    std::uint32_t domain) {
  return std::make_unique<ChildProcess>(program, WithDds(std::move(args), domain));
}

}  // namespace

std::string RobotServerProgram() { return BuiltProgram(HANDPICK_ROBOT_SERVER_PROGRAM); }
std::string OperatorStationProgram() { return BuiltProgram(HANDPICK_OPERATOR_STATION_PROGRAM); }
std::string MonitorProgram() { return BuiltProgram(HANDPICK_MONITOR_PROGRAM); }
std::string VirtualBusProgram() { return BuiltProgram(HANDPICK_VIRTUAL_BUS_PROGRAM); }
std::string TargetInjectorProgram() { return BuiltProgram(HANDPICK_TARGET_INJECTOR_PROGRAM); }

std::vector<std::string> WithDds(std::vector<std::string> args, std::uint32_t domain) {
  const std::vector<std::string> dds_args = handpick::testing::LoopbackArgs(domain);
  args.insert(args.end(), dds_args.begin(), dds_args.end());
  return args;
}

std::filesystem::path TestDirectory() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("handpick-system-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

namespace {

std::filesystem::path ConsoleUrlPath() { return app::DefaultStateDirectory() / "console-url"; }

}  // namespace

int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

void ForgetConsoleUrl() {
  std::error_code ignored;
  std::filesystem::remove(ConsoleUrlPath(), ignored);
}

std::string WaitForConsoleUrl(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(ConsoleUrlPath());
    std::string url;
    if (std::getline(in, url) && !url.empty()) return url;
    std::this_thread::sleep_for(50ms);
  }
  return {};
}

std::string TokenOf(const std::string& console_url) {
  const std::size_t at = console_url.find("#token=");
  return at == std::string::npos ? std::string() : console_url.substr(at + 7);
}

std::filesystem::path WriteTestFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = TestDirectory() / name;
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write the test file " + path.string());
  return path;
}

std::filesystem::path QuickRobotConfigFile() {
  return WriteTestFile("robot-quick.pbtxt", kQuickRobotConfig);
}

std::filesystem::path NoPickStationConfigFile() {
  return WriteTestFile("operator-no-pick.pbtxt", "hand { gestures { harvest_gesture: PINCH } }\n");
}

std::unique_ptr<ChildProcess> StartRobot(std::uint32_t domain, const std::string& robot_id,
                                         std::vector<std::string> extra) {
  std::vector<std::string> args = {"--robot-id", robot_id, "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return Start(RobotServerProgram(), std::move(args), domain);
}

std::unique_ptr<ChildProcess> StartStation(std::uint32_t domain, const std::string& robot_id,
                                           std::vector<std::string> extra) {
  std::vector<std::string> args = {"--robot-id", robot_id, "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return Start(OperatorStationProgram(), std::move(args), domain);
}

std::unique_ptr<ChildProcess> StartMonitor(std::uint32_t domain, std::vector<std::string> args) {
  return Start(MonitorProgram(), std::move(args), domain);
}

std::unique_ptr<ChildProcess> StartVirtualBus(const std::filesystem::path& link) {
  std::filesystem::remove(link);
  auto bus = std::make_unique<ChildProcess>(VirtualBusProgram(),
                                            std::vector<std::string>{"--link", link.string()});
  const std::optional<std::string> pty = bus->ReadLine(30s);
  if (!pty || !std::filesystem::exists(link)) {
    throw std::runtime_error("handpick-virtual-bus did not create " + link.string());
  }
  return bus;
}

std::optional<nlohmann::json> ReadJsonLine(ChildProcess& child, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    const std::optional<std::string> line = child.ReadLine(left);
    if (!line) return std::nullopt;
    if (line->empty() || line->front() != '{') continue;
    nlohmann::json parsed = nlohmann::json::parse(*line, nullptr, /*allow_exceptions=*/false);
    if (parsed.is_object()) return parsed;
  }
}

std::optional<int> Stop(ChildProcess& child, std::chrono::milliseconds grace) {
  child.Signal(SIGTERM);
  return child.WaitForExit(grace);
}

}  // namespace handpick::system_testing
