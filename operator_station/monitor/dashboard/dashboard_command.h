// `handpick-monitor dashboard`: the console's page served read-only for remote viewers (no
// controls on the page, and the server refuses every command message).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "handpick/config/operator.pb.h"
#include "operator_station/console/console_options.h"
#include "shared/app/cli_fwd.h"
#include "shared/dds/participant.h"

namespace handpick::dashboard {

struct DashboardOptions {
  std::uint16_t port = console::kDefaultDashboardPort;  // 0 = any free port (printed on stdout)
  std::string bind_address = "127.0.0.1";
  std::string robot_id = "arm1";
};

// Adds the "dashboard" subcommand with --port and --bind; the caller adds the DDS flags.
CLI::App* AddDashboardCommand(CLI::App& app, DashboardOptions& options);

// Serves the dashboard until `stop_requested` returns true; prints "dashboard: http://…/" on
// `out` once serving. Returns an exit code; throws std::invalid_argument when the port is taken.
int RunDashboard(const dds::Participant& participant, const DashboardOptions& options,
                 const config::OperatorConfig& config, const std::function<bool()>& stop_requested,
                 std::ostream& out);

}  // namespace handpick::dashboard
