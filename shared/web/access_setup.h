// What a program's web endpoint (the operator's console, the read-only dashboard, the Foxglove
// server) needs for the address it is bound to. Beyond loopback anyone on the network can
// connect, so it is HTTPS/WSS only (the configured certificate, else a self-signed one made once
// and kept) with a token; on loopback a token where asked (the console: always) and TLS when a
// certificate is configured.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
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

// The URLs to open, one per address of this machine the bind reaches (all of its IPv4 addresses
// for 0.0.0.0 and ::), the token in the fragment: "https://192.168.1.20:8470/#token=...".
std::vector<std::string> OpenUrls(const PreparedAccess& access, const std::string& bind_address,
                                  std::uint16_t port);

}  // namespace handpick::web
