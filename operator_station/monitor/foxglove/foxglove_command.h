// `handpick-monitor foxglove`: a foxglove.websocket.v1 server with the live DDS telemetry of
// every robot on the domain, the arm's link transforms and its URDF, for Foxglove's panels.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "shared/dds/participant.h"
#include "shared/dds/qos.h"
#include "shared/web/access_setup.h"

namespace handpick::foxglove_bridge {

struct FoxgloveOptions {
  std::string robot_id;  // only this robot; "" = every robot
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 8765;  // 0 = any free port (printed on stdout)
  // robot_server's config whose arm gives the link transforms and URDF; none = built-in.
  std::optional<std::filesystem::path> robot_config;
  double robot_timeout_s = 10.0;   // silence before a robot's channels are unadvertised
  double status_interval_s = 5.0;  // period of the status line on stderr
  std::size_t max_queued_bytes_per_client = 8u << 20;
  // Who may connect besides programs without an Origin (always admitted; its bind_address is
  // set from bind_address): the origins of --allow-origin; beyond loopback WSS and a token.
  web::AccessSettings access;
  // Polled between waits (≤ 100 ms apart); true ends the server.
  std::function<bool()> stop_requested = [] { return false; };
  // Reader QoS per role; empty = dds::QosFor(role). The monitor passes its passive QoS.
  std::function<dds::Qos(dds::Role)> reader_qos{};
};

// Prints "ws://ADDR:PORT" (wss://ADDR:PORT/?token=... beyond loopback) on `out` once listening,
// then serves until SIGINT/SIGTERM (0). 1 on a DDS failure; throws std::runtime_error when the
// port cannot be bound, std::invalid_argument when TLS is needed and cannot be had.
int RunFoxglove(const dds::Participant& participant, const FoxgloveOptions& options,
                std::ostream& out);

}  // namespace handpick::foxglove_bridge
