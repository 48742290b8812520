// What the hand source's configuration means before any source is built: its checks, the
// hand preference and the scripted operator's settings. No sockets or files opened (the
// offline tools use it without the factory's network sources).
#pragma once

#include <vector>

#include "handpick/config/hand.pb.h"
#include "operator_station/sources/hand_selection.h"
#include "operator_station/sources/scripted_operator_options.h"
#include "shared/config/config_loader.h"

namespace handpick::sources {

// Checks what the schema cannot: the source name, file or service URL, the hand preference.
// Empty = fine.
std::vector<config::ConfigIssue> CheckHandSourceConfig(const config::HandSourceConfig& config);

// The configured hand preference (PREFER_RIGHT when unspecified).
HandPreference HandPreferenceOf(const config::HandSourceConfig& config);

// The scripted operator's settings from `config`; drawn fruits lie in `box` scaled by
// scripted.fruit_region_fraction.
ScriptedOperatorOptions ScriptedOptionsFromConfig(const config::HandSourceConfig& config,
                                                  const config::InteractionBoxConfig& box);

}  // namespace handpick::sources
