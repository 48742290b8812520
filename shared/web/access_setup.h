// What a program's web endpoint (the operator's console, the read-only dashboard, the Foxglove
// server) needs for the address it is bound to. Beyond loopback anyone on the network can
// connect, so it is HTTPS/WSS only (the configured certificate, else a self-signed one made once
// and kept) with a token; on loopback a token where asked (the console: always) and TLS when a
// certificate is configured.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "shared/web/access_policy.h"
#include "shared/web/tls_identity.h"

namespace handpick::web {

struct AccessSettings {
  std::string bind_address = "127.0.0.1";
  bool token_on_loopback = false;
  std::optional<TlsFiles> tls_files;         // named in the configuration
  std::vector<std::string> host_names;       // besides IP literals, localhost and this host
  std::vector<std::string> extra_origins;    // e.g. "https://app.foxglove.dev"
  bool allow_missing_origin = false;         // programs (no browser) may connect
  std::filesystem::path certificate_folder;  // where the self-signed pair is kept
};

struct PreparedAccess {
  AccessPolicy policy;
  std::optional<TlsFiles> tls;
  std::string fingerprint;  // of the TLS certificate, "" without TLS
};

// Throws std::invalid_argument saying what to do when TLS is needed and cannot be had.
PreparedAccess PrepareAccess(const AccessSettings& settings);

// What the endpoint serves: a page (http(s)://, the token in the fragment, which the page
// reads) or a WebSocket for programs such as Foxglove (ws(s)://, the token in the query).
enum class UrlKind { kPage, kWebSocket };

// The URLs to open, one per address of this machine the bind reaches (all of its IPv4 addresses
// for 0.0.0.0 and ::): "https://192.168.1.20:8470/#token=...",
// "wss://192.168.1.20:8765/?token=...".
std::vector<std::string> OpenUrls(const PreparedAccess& access, const std::string& bind_address,
                                  std::uint16_t port, UrlKind kind = UrlKind::kPage);

// How every endpoint says where to open it, one line each: "<what>: <url>" per URL, then
// "<what>: TLS certificate <fingerprint> (...)" when it has one.
void AnnounceUrls(std::ostream& out, std::string_view what, const std::vector<std::string>& urls,
                  const PreparedAccess& access);

}  // namespace handpick::web
