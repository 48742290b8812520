// The operator's commands by name and by key, and timed command scripts for unattended
// sessions ("2:ready,4:tracking-on"). Pure: no I/O.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "handpick_operator.h"

namespace handpick::station {

struct CommandSpec {
  std::string_view name;  // as typed in scripts: "ready", "e-stop", ...
  char key;               // terminal key
  handpick_CommandKind kind;
  std::string_view help;
  std::string_view key_label = {};  // what KeyHelp() calls the key, when not `name`
};

// Every command the operator can give, in the order the help lists them.
const std::vector<CommandSpec>& CommandTable();

// The command named `name` ("ready"), or empty.
std::optional<handpick_CommandKind> CommandByName(std::string_view name);
// The command bound to `key`, or empty. 't' toggles tracking using `tracking_on`.
std::optional<handpick_CommandKind> CommandByKey(char key, bool tracking_on);
// The script name of `kind` ("tracking-on").
std::string_view CommandName(handpick_CommandKind kind);

// One step of a command script: at `at_s` seconds after start, send `kind` (with `value`
// for speed).
struct TimedCommand {
  double at_s = 0;
  handpick_CommandKind kind = handpick_CMD_ZERO_MODE;
  double value = 0;
};

// Parses "T:NAME[=VALUE],..." (e.g. "2:ready,4:tracking-on,30:speed=0.5,40:e-stop").
// Throws std::invalid_argument naming the bad item and the accepted names.
std::vector<TimedCommand> ParseCommandScript(std::string_view script);

// The key help shown by the interactive station: "keys:  z zero  r ready ... t tracking on/off
// T tracking off ...".
std::string KeyHelp();

}  // namespace handpick::station
