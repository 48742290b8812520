#include "shared/web/access_policy.h"

#include <arpa/inet.h>
#include <sys/random.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace handpick::web {
namespace {

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// "name:8470" -> "name", "[::1]:8470" -> "::1", "10.0.0.2" -> "10.0.0.2".
std::string_view HostName(std::string_view host) {
  if (host.starts_with('[')) {
    const std::size_t end = host.find(']');
    return end == std::string_view::npos ? host : host.substr(1, end - 1);
  }
  const std::size_t colon = host.rfind(':');
  return colon == std::string_view::npos ? host : host.substr(0, colon);
}

// A DNS name can be pointed at this machine by anyone (DNS rebinding); an IP literal cannot be
// given a foreign origin, and the names in the policy are the operator's own.
bool IsOwnHost(const AccessPolicy& policy, std::string_view host) {
  const std::string_view name = HostName(host);
  if (name.empty()) return false;
  if (IsIpLiteral(name) || EqualsIgnoringCase(name, "localhost")) return true;
  return std::any_of(policy.host_names.begin(), policy.host_names.end(),
                     [&](const std::string& own) { return EqualsIgnoringCase(name, own); });
}

bool SameSecret(std::string_view given, std::string_view expected) {
  if (given.size() != expected.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < given.size(); ++i) {
    difference |= static_cast<unsigned char>(given[i] ^ expected[i]);
  }
  return difference == 0;
}

AccessVerdict Refuse(int status, std::string reason) {
  return {.allowed = false, .status = status, .reason = std::move(reason)};
}

}  // namespace

AccessVerdict CheckOrigin(const AccessPolicy& policy, const RequestIdentity& request) {
  if (!IsOwnHost(policy, request.host)) {
    return Refuse(403, "Host '" + std::string(request.host) +
                           "' is not a name of this machine: open the address the program "
                           "printed at start, or list the name in the configuration's host_names");
  }
  const std::string own =
      std::string(request.tls ? "https://" : "http://") + std::string(request.host);
  if (request.origin.empty()) {
    if (policy.allow_missing_origin) return {};
    return Refuse(403, "no Origin header: only a page served by this server (" + own +
                           ") may open this WebSocket");
  }
  if (EqualsIgnoringCase(request.origin, own)) return {};
  for (const std::string& extra : policy.extra_origins) {
    if (EqualsIgnoringCase(request.origin, extra)) return {};
  }
  return Refuse(403, "Origin '" + std::string(request.origin) + "' is not this server's (" + own +
                         "): pages of other sites may not connect");
}

AccessVerdict CheckToken(const AccessPolicy& policy, const RequestIdentity& request) {
  if (policy.token.empty()) return {};
  const std::string_view given = QueryValue(request.query, "token");
  if (given.empty()) {
    return Refuse(401,
                  "no token: open the URL with #token=... that the program printed at "
                  "start");
  }
  if (!SameSecret(given, policy.token)) {
    return Refuse(401,
                  "wrong token (mistyped, or from an earlier start): open the URL the "
                  "program printed at this start");
  }
  return {};
}

std::string_view QueryValue(std::string_view query, std::string_view key) {
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const std::size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == key) return pair.substr(eq + 1);
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return {};
}

std::string NewAccessToken() {
  std::array<unsigned char, 16> bytes{};
  std::size_t filled = 0;
  while (filled < bytes.size()) {
    const ssize_t got = getrandom(bytes.data() + filled, bytes.size() - filled, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      throw std::runtime_error(std::string("cannot read random bytes for the access token: ") +
                               std::strerror(errno));
    }
    filled += static_cast<std::size_t>(got);
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  for (const unsigned char byte : bytes) {
    token += kHex[byte >> 4];
    token += kHex[byte & 0xf];
  }
  return token;
}

bool IsIpLiteral(std::string_view name) {
  const std::string text(name);
  std::array<unsigned char, 16> bytes{};
  return inet_pton(AF_INET, text.c_str(), bytes.data()) == 1 ||
         inet_pton(AF_INET6, text.c_str(), bytes.data()) == 1;
}

bool IsLoopbackAddress(std::string_view address) {
  const std::string_view name = address.starts_with('[') ? HostName(address) : address;
  return name.starts_with("127.") || name == "::1" || EqualsIgnoringCase(name, "localhost");
}

FailureThrottle::Decision FailureThrottle::RecordFailure(std::string_view remote_ip,
                                                         Clock::time_point now) {
  Prune(now);
  auto it = records_.find(remote_ip);
  if (it == records_.end()) {
    it = records_.emplace(std::string(remote_ip), Record{.window_start = now}).first;
  }
  Record& record = it->second;
  std::uint32_t unlogged_before = 0;
  if (now - record.window_start >= kWindow) {
    unlogged_before = record.unlogged;
    record = Record{.window_start = now};
  }
  ++record.failures;
  Decision decision;
  // The first refusal of a window is logged with the count of the last window's silent ones,
  // so a flood cannot fill the log.
  if (record.failures == 1) {
    decision.log = true;
    decision.suppressed = unlogged_before;
  } else {
    ++record.unlogged;
  }
  if (record.failures > kFreeFailures) {
    const std::uint32_t doublings =
        std::min<std::uint32_t>(record.failures - kFreeFailures - 1, 16);
    decision.delay =
        std::min<std::chrono::milliseconds>(kFirstDelay * (1u << doublings), kMaxDelay);
  }
  return decision;
}

void FailureThrottle::Prune(Clock::time_point now) {
  if (records_.size() < kMaxTrackedAddresses) return;
  std::erase_if(records_,
                [&](const auto& entry) { return now - entry.second.window_start >= kWindow; });
  // Still full (a flood from many addresses): forget the oldest windows first.
  while (records_.size() >= kMaxTrackedAddresses) {
    records_.erase(
        std::min_element(records_.begin(), records_.end(), [](const auto& a, const auto& b) {
          return a.second.window_start < b.second.window_start;
        }));
  }
}

}  // namespace handpick::web
