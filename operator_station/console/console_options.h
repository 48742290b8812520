// How a console is served and what it draws: address, port, read-only, the robot it watches
// and the geometry of the interaction box, the workspace and the arm.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "handpick/config/operator.pb.h"
#include "shared/web/access_policy.h"
#include "shared/web/tls_identity.h"

namespace handpick::console {

// The operator console's port when --console-port is not given (the dashboard's is next).
inline constexpr std::uint16_t kDefaultConsolePort = 8470;
inline constexpr std::uint16_t kDefaultDashboardPort = 8471;

// What the page needs to draw the hand's box, the sector-ring workspace and the arm.
struct ConsoleGeometry {
  std::array<double, 3> box_center_mm{0, 200, 0};    // interaction box centre, Leap frame
  std::array<double, 3> box_size_mm{235, 147, 235};  // width (x), height (y), depth (z)
  double waist_left_deg = 150;                       // workspace waist angle at the box's left edge
  double waist_right_deg = 30;                       // ... and at its right edge
  double min_radius_m = 0.24;
  double max_radius_m = 0.44;
  double min_height_m = -0.09;
  double max_height_m = 0.27;
  // Arm links for drawing from joint angles (seed D-H: d1 = 53 mm, a2..a4 = 200, 179, 140 mm).
  double base_height_m = 0.053;
  std::array<double, 3> link_lengths_m{0.200, 0.179, 0.140};
};

// The box and workspace of the station's mapping configuration (the arm links stay the seed's).
ConsoleGeometry GeometryFrom(const config::OperatorConfig& config);
nlohmann::json ToJson(const ConsoleGeometry& geometry);

// The configured STUN and TURN servers as a page's RTCPeerConnection iceServers ([] = host
// candidates only).
nlohmann::json IceServersJson(const config::WebRtcConfig& webrtc);

struct ConsoleOptions {
  std::string bind_address = "127.0.0.1";    // "0.0.0.0" for phones and laptops on the LAN
  std::uint16_t port = kDefaultConsolePort;  // 0 = any free port
  bool read_only = false;  // dashboard: no controls, and command messages are refused
  // A console in its own process (the dashboard) is a watcher: it reads the watchers' copy of
  // targets and telemetry (dds::kWatcherPartition). The station's console shares the
  // station's participant, which receives the robot's own copy anyway.
  bool watcher = false;
  std::string robot_id = "arm1";
  double push_rate_hz = 20;  // snapshots per second to every page
  std::string title = "handpick console";
  ConsoleGeometry geometry;
  nlohmann::json ice_servers = nlohmann::json::array();  // for the camera video (IceServersJson)
  web::AccessPolicy access;          // Origin, Host and token rules (shared/web/access_setup.h)
  std::optional<web::TlsFiles> tls;  // HTTPS/WSS only when set
  // The station's hand source state ("streaming", "service lost", ...), shown beside the hand;
  // empty in the dashboard, which has no source. Called from the console's threads.
  std::function<std::string()> source_state;
};

}  // namespace handpick::console
