#include "shared/hand/filter_chain_config.h"

#include <algorithm>
#include <array>
#include <optional>
#include <utility>

#include "shared/hand/config_issue.h"

namespace handpick::hand {
namespace {

constexpr std::array<std::pair<std::string_view, FilterKind>, 4> kStageNames{{
    {"deadband", FilterKind::kDeadband},
    {"lwlr", FilterKind::kLwlr},
    {"one_euro", FilterKind::kOneEuro},
    {"speed_gate", FilterKind::kSpeedGate},
}};

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::optional<FilterKind> KindNamed(std::string_view name) {
  for (const auto& [stage_name, kind] : kStageNames) {
    if (stage_name == name) return kind;
  }
  return std::nullopt;
}

std::unique_ptr<PositionFilter> MakeStage(FilterKind kind,
                                          const config::FilterChainConfig& config) {
  switch (kind) {
    case FilterKind::kDeadband:
      return std::make_unique<DeadbandFilter>(ToParams(config.deadband()));
    case FilterKind::kLwlr:
      return std::make_unique<LwlrFilter>(ToParams(config.lwlr()));
    case FilterKind::kOneEuro:
      return std::make_unique<OneEuroFilter>(ToParams(config.one_euro()));
    case FilterKind::kSpeedGate:
      return std::make_unique<SpeedGateFilter>(ToParams(config.speed_gate()));
  }
  return nullptr;
}

}  // namespace

FilterOrder ParseFilterOrder(std::string_view order, const std::string& field) {
  FilterOrder result;
  if (Trim(order).empty()) return result;
  while (true) {
    const auto comma = order.find(',');
    const std::string_view name = Trim(order.substr(0, comma));
    const auto kind = KindNamed(name);
    if (!kind) {
      result.issues.push_back(
          FieldIssue(field, "unknown filter \"" + std::string(name) +
                                "\"; use deadband, lwlr, one_euro or speed_gate"));
    } else if (std::find(result.kinds.begin(), result.kinds.end(), *kind) != result.kinds.end()) {
      result.issues.push_back(
          FieldIssue(field, "filter \"" + std::string(name) + "\" is listed twice; keep one"));
    } else {
      result.kinds.push_back(*kind);
    }
    if (comma == std::string_view::npos) break;
    order.remove_prefix(comma + 1);
  }
  return result;
}

DeadbandParams ToParams(const config::DeadbandConfig& config) {
  return {Eigen::Vector3d(config.x_mm(), config.y_mm(), config.z_mm())};
}

LwlrParams ToParams(const config::LwlrConfig& config) {
  return {config.tau_ms(), config.window_ms(), config.max_samples()};
}

OneEuroParams ToParams(const config::OneEuroConfig& config) {
  return {config.min_cutoff_hz(), config.beta_per_mm(), config.derivative_cutoff_hz()};
}

SpeedGateParams ToParams(const config::SpeedGateConfig& config) {
  return {config.max_speed_mm_s(), config.max_rejected_frames()};
}

std::vector<config::ConfigIssue> ValidateFilterChainConfig(const config::FilterChainConfig& config,
                                                           const std::string& field_prefix) {
  return ParseFilterOrder(config.order(), field_prefix + ".order").issues;
}

std::unique_ptr<FilterChain> MakeFilterChain(const config::FilterChainConfig& config) {
  FilterOrder order = ParseFilterOrder(config.order(), "hand.filters.order");
  if (!order.issues.empty()) throw config::ConfigError(std::move(order.issues));
  std::vector<std::unique_ptr<PositionFilter>> stages;
  for (const FilterKind kind : order.kinds) stages.push_back(MakeStage(kind, config));
  return std::make_unique<FilterChain>(std::move(stages));
}

}  // namespace handpick::hand
