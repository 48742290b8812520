// Messages a console page sends ({"type":"command","id":7,"command":"e-stop","value":0}) and
// the server's replies. Parsing is pure and total: anything malformed becomes an error text
// that names the problem, never an exception.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace handpick::console {

// One operator command from a page: the station's command name ("ready", "speed", ...) and its
// value (speed fraction 0..1; harvest gesture 0 = double tap, 1 = pinch; else ignored).
struct ConsoleCommand {
  std::uint64_t id = 0;  // the page's number for matching the reply
  std::string name;
  double value = 0;
};

// What became of a command: accepted (queued for the robot) or refused, with why.
struct CommandReply {
  bool accepted = false;
  std::string text;
};

// Longest command name a page may send, characters.
inline constexpr std::size_t kMaxCommandNameLength = 32;

// The command in `text`, or an error text (not JSON, not a command, bad name or value).
std::variant<ConsoleCommand, std::string> ParseConsoleCommand(std::string_view text);

// {"type":"reply","id":..,"accepted":..,"text":..} as one line of JSON.
std::string ReplyJson(std::uint64_t id, const CommandReply& reply);

}  // namespace handpick::console
