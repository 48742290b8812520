// What the browser console costs the station: two scripted sessions of the same length, one
// with the console off and one with N Chromium pages open on it, compared on the end-to-end
// latency (hand frame captured -> goal written to the servo bus) and the station's CPU time,
// plus the update rate each page actually got. Ratios against the baseline of the same run.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

// User + system CPU seconds of process `pid` so far (from /proc/PID/stat).
double CpuSeconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  double ticks = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct SessionResult {
  json summary;
  double station_cpu_s = 0;
  json load;  // the browser script's "load" line, when pages were open
};

SessionResult RunSession(int test_case, double seconds, int pages, const std::string& script) {
  const std::uint32_t domain = testing::TestDomain(test_case);
  auto robot = StartRobot(
      domain, "arm1",
      {"--config", QuickRobotConfigFile().string(), "--state-dir", TestDirectory().string()});
  const int port = pages > 0 ? FreePort() : 0;
  ForgetConsoleUrl();
  auto station = StartStation(
      domain, "arm1",
      {"--config", NoPickStationConfigFile().string(), "--auto-start", "--json", "--duration",
       fmt::format("{}", seconds), "--console-port", std::to_string(port)});
  std::unique_ptr<ChildProcess> browser;
  if (pages > 0) {
    const std::string console_url = WaitForConsoleUrl(std::chrono::seconds(30));
    if (console_url.empty()) throw std::runtime_error("the station wrote no console URL");
    browser = std::make_unique<ChildProcess>(
        "/usr/bin/node", std::vector<std::string>{
                             script, "--console", console_url, "--load", std::to_string(pages),
                             "--seconds", fmt::format("{}", seconds - 12), "--artifacts", "/tmp"});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>((seconds - 1) * 1000)));
  SessionResult result;
  result.station_cpu_s = CpuSeconds(station->pid());
  result.summary = ReadJsonLine(*station, 60s).value_or(json::object());
  if (browser) {
    while (const auto line = ReadJsonLine(*browser, 30s)) {
      if ((*line)["step"] == "load") result.load = *line;
      if ((*line)["step"] == "done") break;
    }
  }
  Stop(*robot, 10s);
  return result;
}

}  // namespace
}  // namespace handpick::system_testing

int main(int argc, char** argv) {
  using namespace handpick::system_testing;
  CLI::App app{"console load: station latency and CPU with and without browser pages"};
  double seconds = 40;
  int pages = 3;
  app.add_option("--seconds", seconds, "Length of each session")->check(CLI::Range(15.0, 3600.0));
  app.add_option("--pages", pages, "Chromium pages open on the console")->check(CLI::Range(1, 20));
  CLI11_PARSE(app, argc, argv);
  if (access("/usr/bin/chromium", X_OK) != 0 || access("/usr/bin/node", X_OK) != 0) {
    std::cout << "console load: skipped (needs /usr/bin/chromium and /usr/bin/node)\n";
    return 0;
  }
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  const std::string script =
      std::string(source ? source : HANDPICK_SOURCE_DIR_DEFAULT) + "/tests/js/console_browser.mjs";
  const SessionResult off = RunSession(0, seconds, 0, script);
  const SessionResult on = RunSession(1, seconds, pages, script);
  auto p = [](const SessionResult& r, const char* q) {
    return r.summary.value("latency_ms", json::object()).value(q, 0.0);
  };
  std::cout << fmt::format(
      "console load, {:.0f} s sessions, {} pages:\n"
      "  latency p50 {:.3f} -> {:.3f} ms (x{:.2f}), p99 {:.3f} -> {:.3f} ms (x{:.2f})\n"
      "  station CPU {:.2f} -> {:.2f} s (x{:.2f})\n  page update rates (Hz): {}\n",
      seconds, pages, p(off, "p50"), p(on, "p50"), p(on, "p50") / std::max(p(off, "p50"), 1e-9),
      p(off, "p99"), p(on, "p99"), p(on, "p99") / std::max(p(off, "p99"), 1e-9), off.station_cpu_s,
      on.station_cpu_s, on.station_cpu_s / std::max(off.station_cpu_s, 1e-9),
      on.load.value("rates_hz", json::array()).dump());
  return on.load.is_null() ? 1 : 0;
}
