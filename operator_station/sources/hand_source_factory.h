// Builds the hand source the configuration names: "scripted", "leapc", a Leap service URL
// ("ws://HOST:PORT[/PATH]") or a recording path. The WebSocket source brings Boost.Beast in,
// so the factory is a library of its own (handpick_hand_source_factory); what only reads the
// configuration is in hand_source_config.h.
#pragma once

#include <memory>

#include "handpick/config/hand.pb.h"
#include "operator_station/sources/hand_source_config.h"
#include "operator_station/sources/hand_source_interface.h"

namespace handpick::sources {

// The configured source, ready to Next(). Throws config::ConfigError when the configuration
// is unusable (unknown source, missing file, bad service URL: the message says what to do),
// LeapCLibraryError when libLeapC.so cannot be found, and std::runtime_error when the device
// or file cannot be opened. An absent Leap service is no error: that source keeps retrying.
// A recording is a RecordingSource and "scripted" a ScriptedOperator; the station needs only
// the interface (SetRobotBusy, FruitsToPick), while tests dynamic_cast to read a scripted plan
// or its truth.
std::unique_ptr<HandSourceInterface> MakeHandSource(const config::HandSourceConfig& config,
                                                    const config::InteractionBoxConfig& box);

// Same, from the whole hand pipeline configuration (its source and mapping.box).
std::unique_ptr<HandSourceInterface> MakeHandSource(const config::HandPipelineConfig& config);

}  // namespace handpick::sources
