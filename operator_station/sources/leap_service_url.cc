#include "operator_station/sources/leap_service_url.h"

#include <charconv>

namespace handpick::sources {
namespace {

constexpr std::string_view kScheme = "ws://";

// "HOST" or "HOST:PORT" (IPv6 literals in brackets: "[::1]:6437") into `url`.
bool ParseAuthority(std::string_view authority, LeapServiceUrl* url, std::string* error) {
  std::string_view host = authority;
  std::string_view port;
  if (authority.starts_with('[')) {
    const std::size_t close = authority.find(']');
    if (close == std::string_view::npos) {
      *error = "the IPv6 address has no closing ']'";
      return false;
    }
    host = authority.substr(1, close - 1);
    const std::string_view rest = authority.substr(close + 1);
    if (!rest.empty() && !rest.starts_with(':')) {
      *error = "expected ':PORT' after the IPv6 address";
      return false;
    }
    if (!rest.empty()) port = rest.substr(1);
  } else if (const std::size_t colon = authority.rfind(':'); colon != std::string_view::npos) {
    host = authority.substr(0, colon);
    port = authority.substr(colon + 1);
  }
  if (host.empty()) {
    *error = "no host (write ws://127.0.0.1:6437 for this machine)";
    return false;
  }
  url->host = std::string(host);
  if (port.empty()) return true;
  unsigned value = 0;
  const auto [end, status] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (status != std::errc() || end != port.data() + port.size() || value == 0 || value > 65535) {
    *error = "port \"" + std::string(port) + "\" is not a number from 1 to 65535";
    return false;
  }
  url->port = static_cast<std::uint16_t>(value);
  return true;
}

}  // namespace

std::string LeapServiceUrl::ToString() const {
  const bool ipv6 = host.find(':') != std::string::npos;
  return std::string(kScheme) + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port) +
         path;
}

bool IsLeapServiceUrl(std::string_view source) {
  return source.starts_with(kScheme) || source.starts_with("wss://");
}

std::optional<LeapServiceUrl> ParseLeapServiceUrl(std::string_view url, std::string* error) {
  if (!url.starts_with(kScheme)) {
    *error = "\"" + std::string(url) +
             "\" does not start with ws:// (the Leap service speaks plain WebSocket, e.g. " +
             std::string(kDefaultLeapServiceUrl) + ")";
    return std::nullopt;
  }
  const std::string_view rest = url.substr(kScheme.size());
  const std::size_t slash = rest.find('/');
  LeapServiceUrl parsed;
  if (!ParseAuthority(rest.substr(0, slash), &parsed, error)) {
    *error = "\"" + std::string(url) + "\": " + *error;
    return std::nullopt;
  }
  if (slash != std::string_view::npos && slash + 1 < rest.size()) {
    parsed.path = std::string(rest.substr(slash));
  }
  return parsed;
}

}  // namespace handpick::sources
