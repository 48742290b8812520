#include "operator_station/console/console_options.h"

namespace handpick::console {

ConsoleGeometry GeometryFrom(const config::OperatorConfig& config) {
  const auto& box = config.hand().mapping().box();
  const auto& workspace = config.hand().mapping().workspace();
  ConsoleGeometry geometry;
  geometry.box_center_mm = {box.center_x_mm(), box.center_y_mm(), box.center_z_mm()};
  geometry.box_size_mm = {box.width_mm(), box.height_mm(), box.depth_mm()};
  geometry.waist_left_deg = workspace.waist_left_deg();
  geometry.waist_right_deg = workspace.waist_right_deg();
  geometry.min_radius_m = workspace.min_radius_m();
  geometry.max_radius_m = workspace.max_radius_m();
  geometry.min_height_m = workspace.min_height_m();
  geometry.max_height_m = workspace.max_height_m();
  return geometry;
}

nlohmann::json ToJson(const ConsoleGeometry& geometry) {
  return {
      {"box_center_mm", geometry.box_center_mm},   {"box_size_mm", geometry.box_size_mm},
      {"waist_left_deg", geometry.waist_left_deg}, {"waist_right_deg", geometry.waist_right_deg},
      {"min_radius_m", geometry.min_radius_m},     {"max_radius_m", geometry.max_radius_m},
      {"min_height_m", geometry.min_height_m},     {"max_height_m", geometry.max_height_m},
      {"base_height_m", geometry.base_height_m},   {"link_lengths_m", geometry.link_lengths_m}};
}

nlohmann::json IceServersJson(const config::WebRtcConfig& webrtc) {
  nlohmann::json servers = nlohmann::json::array();
  if (!webrtc.stun_url().empty()) servers.push_back({{"urls", webrtc.stun_url()}});
  if (webrtc.has_turn()) {
    servers.push_back({{"urls", webrtc.turn().url()},
                       {"username", webrtc.turn().username()},
                       {"credential", webrtc.turn().credential()}});
  }
  return servers;
}

}  // namespace handpick::console
