// The `foxglove` subcommand's options on a CLI11 app (handpick-monitor registers it).
#pragma once

#include "operator_station/monitor/foxglove/foxglove_command.h"
#include "shared/app/cli_fwd.h"

namespace handpick::foxglove_bridge {

// Adds `foxglove` with its own options to `app`; the caller adds the DDS flags.
CLI::App* AddFoxgloveCommand(CLI::App& app, FoxgloveOptions& options);

}  // namespace handpick::foxglove_bridge
