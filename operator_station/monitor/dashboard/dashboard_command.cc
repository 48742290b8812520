#include "operator_station/monitor/dashboard/dashboard_command.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <ostream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "operator_station/console/console_access.h"
#include "operator_station/console/console_service.h"
#include "shared/app/program.h"

namespace handpick::dashboard {

CLI::App* AddDashboardCommand(CLI::App& app, DashboardOptions& options) {
  CLI::App* dashboard = app.add_subcommand(
      "dashboard",
      "Serve the operator console's page read-only over HTTP for remote viewers (phones, "
      "laptops): live hand, arm, plots, mode, phase, faults; no controls, commands refused");
  dashboard->add_option("--port", options.port, "TCP port (0 = any free port, printed on stdout)")
      ->capture_default_str();
  dashboard
      ->add_option("--bind", options.bind_address,
                   "Address to listen on (0.0.0.0 for every interface on the LAN: HTTPS with a "
                   "token, printed as the URL to open)")
      ->capture_default_str();
  return dashboard;
}

int RunDashboard(const dds::Participant& participant, const DashboardOptions& options,
                 const config::OperatorConfig& config, const std::function<bool()>& stop_requested,
                 std::ostream& out) {
  console::ConsoleOptions console;
  console.bind_address = options.bind_address;
  console.port = options.port;
  console.read_only = true;
  console.watcher = true;
  console.robot_id = options.robot_id;
  console.title = "handpick dashboard";
  console.geometry = console::GeometryFrom(config);
  console.ice_servers = console::IceServersJson(config.webrtc());
  web::PreparedAccess access;
  try {
    access = web::PrepareAccess(console::WebAccessSettings(config, options.bind_address, false));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("dashboard --bind ") + options.bind_address + ": " +
                                e.what());
  }
  console.access = access.policy;
  console.tls = access.tls;
  console::ConsoleService service(participant, console, nullptr);
  try {
    service.Start();
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string("dashboard: ") + e.what());
  }
  const std::vector<std::string> urls = web::OpenUrls(access, options.bind_address, service.port());
  web::AnnounceUrls(out, "dashboard", urls, access);
  if (!urls.empty() && !access.policy.token.empty()) {
    try {
      console::WriteUrlFile(console::ConsoleUrlFile(true), urls.front());
    } catch (const std::runtime_error& e) {
      out << "dashboard: " << e.what() << "\n";
    }
  }
  out << std::flush;
  while (!stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  service.Stop();
  return app::kExitOk;
}

}  // namespace handpick::dashboard
