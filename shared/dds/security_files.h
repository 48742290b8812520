// The DDS Security files of one identity, as deploy/security/make-identities.sh lays them out,
// and the Cyclone <Security> configuration that uses them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace handpick::dds {

// Highest domain id the DDS Security access-control plugin accepts in governance and
// permissions documents (the plain DDS layer allows up to 232).
inline constexpr std::uint32_t kMaxSecureDomainId = 230;

struct SecurityFiles {
  std::string identity;                  // e.g. "operator"
  std::filesystem::path identity_ca;     // DIR/identity_ca.pem
  std::filesystem::path permissions_ca;  // DIR/permissions_ca.pem
  std::filesystem::path governance;      // DIR/governance.p7s
  std::filesystem::path certificate;     // DIR/IDENTITY/cert.pem
  std::filesystem::path private_key;     // DIR/IDENTITY/key.pem
  std::filesystem::path permissions;     // DIR/IDENTITY/permissions.p7s
};

// The files of `identity` under `dir` (made absolute).
SecurityFiles SecurityFilesFor(const std::filesystem::path& dir, const std::string& identity);

// Checks an identity name: 1..64 characters of [A-Za-z0-9_-]. Returns "" or what is wrong.
std::string ValidateIdentityName(const std::string& identity);

// One line per file that is missing or unreadable: "identity certificate /x/robot/cert.pem".
std::vector<std::string> MissingSecurityFiles(const SecurityFiles& files);

// A Cyclone configuration fragment enabling the builtin authentication, access-control and
// cryptographic plugins (found by their short names) with `files`.
std::string SecurityConfigFragment(const SecurityFiles& files);

}  // namespace handpick::dds
