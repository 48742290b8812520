#include "operator_station/station/operator_commands.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace handpick::station {
namespace {

double ParseNumber(std::string_view text, std::string_view item) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    throw std::invalid_argument("command script item '" + std::string(item) + "': '" +
                                std::string(text) + "' is not a number");
  }
  return value;
}

std::string AcceptedNames() {
  std::string names;
  for (const CommandSpec& spec : CommandTable()) {
    names += (names.empty() ? "" : ", ") + std::string(spec.name);
  }
  return names;
}

TimedCommand ParseItem(std::string_view item) {
  const auto colon = item.find(':');
  if (colon == std::string_view::npos) {
    throw std::invalid_argument("command script item '" + std::string(item) +
                                "' needs the form SECONDS:NAME, e.g. 2:ready");
  }
  TimedCommand command;
  command.at_s = ParseNumber(item.substr(0, colon), item);
  std::string_view name = item.substr(colon + 1);
  const auto equals = name.find('=');
  if (equals != std::string_view::npos) {
    command.value = ParseNumber(name.substr(equals + 1), item);
    name = name.substr(0, equals);
  }
  const auto kind = CommandByName(name);
  if (!kind) {
    throw std::invalid_argument("command script item '" + std::string(item) + "': unknown '" +
                                std::string(name) + "'; use one of " + AcceptedNames());
  }
  command.kind = *kind;
  return command;
}

}  // namespace

const std::vector<CommandSpec>& CommandTable() {
  static const std::vector<CommandSpec> table = {
      {"zero", 'z', handpick_CMD_ZERO_MODE, "zero mode: arm straight up"},
      {"ready", 'r', handpick_CMD_PICKING_READY_MODE, "picking-ready mode"},
      {"drop", 'd', handpick_CMD_DROP_MODE, "fruit-dropping mode: over the basket"},
      // t toggles (CommandByKey); T only ever turns tracking off, whatever the station
      // believes the robot's state is.
      {"tracking-on", 't', handpick_CMD_TRACKING_ON, "follow the hand (t toggles)",
       "tracking on/off"},
      {"tracking-off", 'T', handpick_CMD_TRACKING_OFF, "stop following the hand", "tracking off"},
      {"pick", 'p', handpick_CMD_PICK, "pick now (as the harvest gesture)"},
      {"speed", 's', handpick_CMD_SET_SPEED, "arm speed 0..1 (s cycles 0.3/0.6/1.0)"},
      {"gesture", 'g', handpick_CMD_SET_HARVEST_GESTURE,
       "harvest gesture (g toggles double tap/pinch)"},
      {"e-stop", ' ', handpick_CMD_EMERGENCY_STOP, "EMERGENCY STOP (space)"},
      {"reset", 'f', handpick_CMD_FAULT_RESET, "fault reset"},
      {"self-check", 'c', handpick_CMD_SELF_CHECK, "run the self-check"},
      {"re-arm", 'a', handpick_CMD_REARM, "resume after a link loss"},
      {"yes", 'y', handpick_CMD_CONFIRM_YES, "the self-check's motion was as it asked"},
      {"no", 'n', handpick_CMD_CONFIRM_NO, "it was not"},
  };
  return table;
}

std::optional<handpick_CommandKind> CommandByName(std::string_view name) {
  for (const CommandSpec& spec : CommandTable()) {
    if (spec.name == name) return spec.kind;
  }
  return std::nullopt;
}

std::optional<handpick_CommandKind> CommandByKey(char key, bool tracking_on) {
  if (key == 't') return tracking_on ? handpick_CMD_TRACKING_OFF : handpick_CMD_TRACKING_ON;
  if (key == 'e' || key == 'E') return handpick_CMD_EMERGENCY_STOP;
  for (const CommandSpec& spec : CommandTable()) {
    if (spec.key == key) return spec.kind;
  }
  return std::nullopt;
}

std::string_view CommandName(handpick_CommandKind kind) {
  for (const CommandSpec& spec : CommandTable()) {
    if (spec.kind == kind) return spec.name;
  }
  return "unknown";
}

std::vector<TimedCommand> ParseCommandScript(std::string_view script) {
  std::vector<TimedCommand> commands;
  while (!script.empty()) {
    const auto comma = script.find(',');
    const std::string_view item = script.substr(0, comma);
    if (!item.empty()) commands.push_back(ParseItem(item));
    if (comma == std::string_view::npos) break;
    script.remove_prefix(comma + 1);
  }
  return commands;
}

std::string KeyHelp() {
  std::string help = "keys:";
  for (const CommandSpec& spec : CommandTable()) {
    help += "  ";
    help += spec.key == ' ' ? std::string("space/e") : std::string(1, spec.key);
    help += " " + std::string(spec.key_label.empty() ? spec.name : spec.key_label);
  }
  return help + "  q quit";
}

}  // namespace handpick::station
