// Builds the hand source the configuration names: "scripted", "leapc", or a recording path.
#pragma once

#include <memory>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "operator_station/sources/hand_source_interface.h"
#include "operator_station/sources/scripted_operator_options.h"
#include "shared/config/config_loader.h"

namespace handpick::sources {

// Checks what the schema cannot: the source name or file, the hand preference. Empty = fine.
std::vector<config::ConfigIssue> CheckHandSourceConfig(const config::HandSourceConfig& config);

// The scripted operator's settings from `config`; drawn fruits lie in `box` scaled by
// scripted.fruit_region_fraction.
ScriptedOperatorOptions ScriptedOptionsFromConfig(const config::HandSourceConfig& config,
                                                  const config::InteractionBoxConfig& box);

// The configured source, ready to Next(). Throws config::ConfigError when the configuration
// is unusable (unknown source, missing file: the message says what to do), LeapCLibraryError
// when libLeapC.so cannot be found, and std::runtime_error when the device or file cannot be
// opened. A recording is a
// RecordingSource and "scripted" a ScriptedOperator; the station needs only the interface
// (SetRobotBusy, FruitsToPick), while tests dynamic_cast to read a scripted plan or its truth.
std::unique_ptr<HandSourceInterface> MakeHandSource(const config::HandSourceConfig& config,
                                                    const config::InteractionBoxConfig& box);

// Same, from the whole hand pipeline configuration (its source and mapping.box).
std::unique_ptr<HandSourceInterface> MakeHandSource(const config::HandPipelineConfig& config);

}  // namespace handpick::sources
