#include "operator_station/console/console_command.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "shared/wire/sample_json.h"

namespace handpick::console {
namespace {

using nlohmann::json;

bool IsCommandName(const std::string& name) {
  if (name.empty() || name.size() > kMaxCommandNameLength) return false;
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || c == '-')) return false;
  }
  return true;
}

}  // namespace

std::variant<ConsoleCommand, std::string> ParseConsoleCommand(std::string_view text) {
  const json message = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded() || !message.is_object())
    return std::string("message is not a JSON object");
  if (message.value("type", json()) != "command")
    return std::string("message type is not \"command\"");
  ConsoleCommand command;
  if (const auto id = message.find("id"); id != message.end()) {
    if (!id->is_number_unsigned()) return std::string("\"id\" must be a non-negative integer");
    command.id = id->get<std::uint64_t>();
  }
  const auto name = message.find("command");
  if (name == message.end() || !name->is_string() || !IsCommandName(name->get<std::string>())) {
    return std::string("\"command\" must be a command name of up to 32 letters and dashes");
  }
  command.name = name->get<std::string>();
  if (const auto value = message.find("value"); value != message.end()) {
    if (!value->is_number() || !std::isfinite(value->get<double>()) || value->get<double>() < 0 ||
        value->get<double>() > 1) {
      return std::string("\"value\" must be a number from 0 to 1");
    }
    command.value = value->get<double>();
  }
  return command;
}

std::string ReplyJson(std::uint64_t id, const CommandReply& reply) {
  return wire::ToJsonLine(
      {{"type", "reply"}, {"id", id}, {"accepted", reply.accepted}, {"text", reply.text}});
}

}  // namespace handpick::console
