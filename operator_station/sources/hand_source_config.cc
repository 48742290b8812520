#include "operator_station/sources/hand_source_config.h"

#include <filesystem>
#include <optional>
#include <system_error>

#include "operator_station/sources/leap_service_url.h"

namespace handpick::sources {
namespace {

constexpr char kSourceField[] = "hand.source.source";

config::ConfigIssue Issue(const std::string& field, const std::string& reason) {
  config::ConfigIssue issue;
  issue.file = "<hand source configuration>";
  issue.field = field;
  issue.reason = reason;
  return issue;
}

std::optional<config::ConfigIssue> CheckSourceName(const std::string& source) {
  if (source == "scripted" || source == "leapc") return std::nullopt;
  if (IsLeapServiceUrl(source)) {
    std::string error;
    if (ParseLeapServiceUrl(source, &error)) return std::nullopt;
    return Issue(kSourceField, "Leap service URL " + error);
  }
  std::error_code error;
  if (std::filesystem::is_regular_file(source, error)) return std::nullopt;
  return Issue(kSourceField,
               "\"" + source + "\" is neither \"scripted\", \"leapc\", a Leap service URL (" +
                   std::string(kDefaultLeapServiceUrl) +
                   ") nor an existing recording file (.ndjson.gz, .ndjson or .mcap): fix the "
                   "path or pick a source");
}

Eigen::Vector3d FruitOf(const config::FruitPositionConfig& fruit) {
  return Eigen::Vector3d(fruit.x_mm(), fruit.y_mm(), fruit.z_mm());
}

}  // namespace

std::vector<config::ConfigIssue> CheckHandSourceConfig(const config::HandSourceConfig& config) {
  std::vector<config::ConfigIssue> issues;
  if (auto issue = CheckSourceName(config.source())) issues.push_back(*issue);
  if (config.hand_preference() == config::HAND_PREFERENCE_UNSPECIFIED) {
    issues.push_back(
        Issue("hand.source.hand_preference", "must be PREFER_RIGHT, PREFER_LEFT or FIRST_HAND"));
  }
  return issues;
}

HandPreference HandPreferenceOf(const config::HandSourceConfig& config) {
  switch (config.hand_preference()) {
    case config::PREFER_LEFT:
      return HandPreference::kPreferLeft;
    case config::FIRST_HAND:
      return HandPreference::kFirst;
    default:
      return HandPreference::kPreferRight;
  }
}

ScriptedOperatorOptions ScriptedOptionsFromConfig(const config::HandSourceConfig& config,
                                                  const config::InteractionBoxConfig& box) {
  const config::ScriptedOperatorConfig& s = config.scripted();
  ScriptedOperatorOptions o;
  o.seed = config.seed();
  o.realtime = config.realtime();
  o.loop = config.loop();
  o.side = config.hand_preference() == config::PREFER_LEFT ? hand::HandSide::kLeft
                                                           : hand::HandSide::kRight;
  o.frame_rate_hz = s.frame_rate_hz();
  for (const auto& fruit : s.fruit()) o.fruits_mm.push_back(FruitOf(fruit));
  o.fruit_count = s.fruit_count();
  o.region_center_mm = Eigen::Vector3d(box.center_x_mm(), box.center_y_mm(), box.center_z_mm());
  o.region_size_mm =
      Eigen::Vector3d(box.width_mm(), box.height_mm(), box.depth_mm()) * s.fruit_region_fraction();
  o.fitts_intercept_s = s.fitts_intercept_s();
  o.fitts_slope_s_per_bit = s.fitts_slope_s_per_bit();
  o.fitts_target_width_mm = s.fitts_target_width_mm();
  o.pause_before_tap_s = {s.min_pause_before_tap_s(), s.max_pause_before_tap_s()};
  o.pause_after_tap_s = {s.min_pause_after_tap_s(), s.max_pause_after_tap_s()};
  o.tap_depth_mm = {s.min_tap_depth_mm(), s.max_tap_depth_mm()};
  o.tap_duration_s = {s.min_tap_duration_s(), s.max_tap_duration_s()};
  o.tap_gap_s = {s.min_tap_gap_s(), s.max_tap_gap_s()};
  o.palm_tap_follow_fraction = s.palm_tap_follow_fraction();
  o.tremor_hz = {s.min_tremor_hz(), s.max_tremor_hz()};
  o.tremor_amplitude_mm = s.tremor_amplitude_mm();
  o.static_range_mm =
      Eigen::Vector3d(s.static_range_x_mm(), s.static_range_y_mm(), s.static_range_z_mm());
  o.hand_loss_probability = s.hand_loss_probability();
  o.hand_loss_s = {s.min_hand_loss_s(), s.max_hand_loss_s()};
  o.start_hold_s = s.start_hold_s();
  return o;
}

}  // namespace handpick::sources
