// Building the palm filter chain from configuration (`hand.filters`), with the semantic checks
// the schema cannot express (stage names, duplicates).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "shared/config/config_loader.h"
#include "shared/hand/deadband_filter.h"
#include "shared/hand/filter_chain.h"
#include "shared/hand/lwlr_filter.h"
#include "shared/hand/one_euro_filter.h"
#include "shared/hand/speed_gate_filter.h"

namespace handpick::hand {

enum class FilterKind : std::uint8_t { kDeadband, kLwlr, kOneEuro, kSpeedGate };

// The stage names of `order` ("speed_gate,lwlr,deadband"), or the issues found (unknown or repeated
// names), reported on `field` (e.g. "hand.filters.order").
struct FilterOrder {
  std::vector<FilterKind> kinds;
  std::vector<config::ConfigIssue> issues;
};
FilterOrder ParseFilterOrder(std::string_view order, const std::string& field);

// Plain parameter structs from their configuration messages.
DeadbandParams ToParams(const config::DeadbandConfig& config);
LwlrParams ToParams(const config::LwlrConfig& config);
OneEuroParams ToParams(const config::OneEuroConfig& config);
SpeedGateParams ToParams(const config::SpeedGateConfig& config);

// Issues of `config` beyond the schema's bounds; `field_prefix` is its path, e.g. "hand.filters".
std::vector<config::ConfigIssue> ValidateFilterChainConfig(const config::FilterChainConfig& config,
                                                           const std::string& field_prefix);

// The chain `config` describes. Throws config::ConfigError when it is invalid (start-up only).
std::unique_ptr<FilterChain> MakeFilterChain(const config::FilterChainConfig& config);

}  // namespace handpick::hand
