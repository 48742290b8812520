// Where the Leap tracking service's WebSocket listens: "ws://HOST[:PORT][/PATH]", as
// `--source` names it. Pure parsing, no sockets.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace handpick::sources {

// The service's own address: the Leap service 2–4 and Ultraleap's tracking WebSocket server
// listen on port 6437 and serve protocol version 6 at /v6.json.
inline constexpr std::string_view kDefaultLeapServiceUrl = "ws://127.0.0.1:6437/v6.json";

struct LeapServiceUrl {
  std::string host;
  std::uint16_t port = 6437;
  std::string path = "/v6.json";

  // Back to "ws://host:port/path".
  std::string ToString() const;
};

// True when `source` names the service ("ws://..."), so the factory picks this source.
bool IsLeapServiceUrl(std::string_view source);

// Parses `url`; nullopt with `*error` saying what is wrong (e.g. "port 70000 is not 1–65535").
// "wss://" is refused: the service speaks plain WebSocket on the loopback interface.
std::optional<LeapServiceUrl> ParseLeapServiceUrl(std::string_view url, std::string* error);

}  // namespace handpick::sources
