// Who may use a web endpoint. A browser lets any page it shows open a WebSocket to 127.0.0.1
// (there is no CORS for WebSockets) and a DNS name can be rebound to the loopback address, so
// the server checks three things before a guarded endpoint answers: the Host is this machine
// (an IP literal, localhost or a configured name), the Origin is the server's own (or one
// listed), and the request carries the session's token. Pure functions and a throttle, so the
// rules are tested without sockets.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace handpick::web {

struct AccessPolicy {
  // The session's secret; empty = guarded endpoints need no token (loopback read-only views).
  std::string token;
  // A WebSocket without an Origin header comes from a program (browsers always send one):
  // the Foxglove desktop app, a Node.js client. The operator's console refuses it.
  bool allow_missing_origin = false;
  // Origins accepted besides the server's own, e.g. "https://app.foxglove.dev".
  std::vector<std::string> extra_origins;
  // Host names accepted in the Host header besides IP literals and "localhost" (this
  // machine's name, for a phone on the LAN that opens https://NAME:PORT/).
  std::vector<std::string> host_names;
};

struct AccessVerdict {
  bool allowed = true;
  int status = 200;    // 403 wrong origin or host, 401 token missing or wrong
  std::string reason;  // for the refusal's body and the log, says what to do
};

// What the server knows of one request: its Host and Origin headers (empty when absent), the
// query string ("token=..."), and whether it arrived over TLS.
struct RequestIdentity {
  std::string_view host;
  std::string_view origin;
  std::string_view query;
  bool tls = false;
};

// The Host and Origin rules, for a WebSocket upgrade.
AccessVerdict CheckOrigin(const AccessPolicy& policy, const RequestIdentity& request);
// The token rule (constant-time comparison), for guarded endpoints.
AccessVerdict CheckToken(const AccessPolicy& policy, const RequestIdentity& request);

// The value of `key` in an URL query "a=1&token=abc" ("" when absent); no %-decoding, which
// tokens do not need.
std::string_view QueryValue(std::string_view query, std::string_view key);

// 128 random bits as 32 lowercase hex digits, from the kernel's random source; throws
// std::runtime_error if it cannot be read.
std::string NewAccessToken();

// True for an IPv4 or IPv6 address written as such ("10.0.0.2", "::1"), not a name.
bool IsIpLiteral(std::string_view name);

// True for 127.0.0.0/8, ::1 and "localhost": an address only this machine can reach.
bool IsLoopbackAddress(std::string_view address);

// Slows down guessing: the refusals of one remote address within a window are answered later
// and later (none for the first few, then doubling up to a cap), and only the first refusal of
// each window is logged, with the number left unlogged in the window before. A correct request is
// never delayed, so the operator's own page and its e-stop are not slowed by someone else's
// failures.
class FailureThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  struct Decision {
    std::chrono::milliseconds delay{0};
    bool log = false;              // log this refusal (the first of its window)
    std::uint32_t suppressed = 0;  // refusals of the previous window that were not logged
  };

  Decision RecordFailure(std::string_view remote_ip, Clock::time_point now);
  std::size_t tracked_addresses() const { return records_.size(); }

  static constexpr auto kWindow = std::chrono::seconds(60);
  static constexpr std::uint32_t kFreeFailures = 3;
  static constexpr auto kFirstDelay = std::chrono::milliseconds(250);
  static constexpr auto kMaxDelay = std::chrono::seconds(4);
  static constexpr std::size_t kMaxTrackedAddresses = 1024;

 private:
  struct Record {
    Clock::time_point window_start;
    std::uint32_t failures = 0;
    std::uint32_t unlogged = 0;
  };
  void Prune(Clock::time_point now);

  std::map<std::string, Record, std::less<>> records_;
};

}  // namespace handpick::web
