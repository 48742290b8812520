// Starting the handpick programs for system tests: robot_server, operator_station,
// handpick-monitor and handpick-virtual-bus as real child processes on a test DDS domain
// (loopback profile, per-process domain tag), plus the configuration files the tests write.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/child_process.h"

namespace handpick::system_testing {

using handpick::testing::ChildProcess;

// Robot settings that make picks quick (full speed, short tool waits) and the status frequent,
// so a test sees changes within a tenth of a second instead of the 1 Hz default.
inline constexpr const char* kQuickRobotConfig = R"pb(
  control { status_rate_hz: 10 }
  motion { default_speed_scale: 1 }
  harvest { cut_ms: 300 tool_settle_ms: 150 }
)pb";

// kQuickRobotConfig written to a file, for robot_server --config.
std::filesystem::path QuickRobotConfigFile();
// An operator_station --config whose harvest gesture (pinch) is one the scripted operator never
// makes: it moves the hand among the fruits, so the arm has targets to follow, without picks.
std::filesystem::path NoPickStationConfigFile();

// Paths of the programs under test (compile definitions of the test targets).
std::string RobotServerProgram();
std::string OperatorStationProgram();
std::string MonitorProgram();
std::string VirtualBusProgram();
std::string TargetInjectorProgram();

// `args` followed by --domain and --dds-profile of the loopback test profile.
std::vector<std::string> WithDds(std::vector<std::string> args, std::uint32_t domain);

// A directory private to this test process (created on first use) for files and links.
std::filesystem::path TestDirectory();
// Writes `text` to `name` in TestDirectory(); returns its path.
std::filesystem::path WriteTestFile(const std::string& name, const std::string& text);

// robot_server for `robot_id` on `domain` with `extra` flags (e.g. --hardware, --config).
std::unique_ptr<ChildProcess> StartRobot(std::uint32_t domain, const std::string& robot_id,
                                         std::vector<std::string> extra = {});
// operator_station for `robot_id` on `domain` with `extra` flags.
std::unique_ptr<ChildProcess> StartStation(std::uint32_t domain, const std::string& robot_id,
                                           std::vector<std::string> extra);
// handpick-monitor with `args` (subcommand first) on `domain`.
std::unique_ptr<ChildProcess> StartMonitor(std::uint32_t domain, std::vector<std::string> args);

// handpick-virtual-bus serving the default four-servo chain at `link`; waits until the pty is
// up. Throws std::runtime_error when it does not come up.
std::unique_ptr<ChildProcess> StartVirtualBus(const std::filesystem::path& link);

// A TCP port the OS reports free on 127.0.0.1 right now (for a console or dashboard).
int FreePort();

// The console URL with its token (https://...#token=...) that operator_station writes to the
// state folder's console-url at start: ForgetConsoleUrl() before starting the station, then
// WaitForConsoleUrl(); "" when none came within `timeout`.
void ForgetConsoleUrl();
std::string WaitForConsoleUrl(std::chrono::milliseconds timeout);
// The token in a console URL ("" if it has none).
std::string TokenOf(const std::string& console_url);

// The next stdout line of `child` that parses as a JSON object, or nullopt on timeout or EOF.
std::optional<nlohmann::json> ReadJsonLine(ChildProcess& child, std::chrono::milliseconds timeout);

// Asks `child` to stop (SIGTERM) and returns its exit code, or nullopt while it still runs
// (its ChildProcess then kills it when destroyed).
std::optional<int> Stop(ChildProcess& child, std::chrono::milliseconds grace);

}  // namespace handpick::system_testing
