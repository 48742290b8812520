#include "shared/dds/security_files.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <stdexcept>

namespace handpick::dds {
namespace {

constexpr std::size_t kMaxIdentityLength = 64;

// A file: URI for Cyclone; rejects characters that would break the XML it goes into.
std::string FileUri(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.find_first_of("<>&\",") != std::string::npos) {
    throw std::invalid_argument(fmt::format(
        "DDS Security file path '{}' contains one of < > & \" , which the Cyclone configuration "
        "cannot carry; move the security directory to a plainer path",
        text));
  }
  return "file:" + text;
}

std::string PluginLibrary(const char* library, const char* plugin) {
  return fmt::format(
      R"(<Library path="{0}" initFunction="init_{1}" finalizeFunction="finalize_{1}"/>)", library,
      plugin);
}

}  // namespace

SecurityFiles SecurityFilesFor(const std::filesystem::path& dir, const std::string& identity) {
  const std::filesystem::path root = std::filesystem::absolute(dir);
  const std::filesystem::path own = root / identity;
  return SecurityFiles{.identity = identity,
                       .identity_ca = root / "identity_ca.pem",
                       .permissions_ca = root / "permissions_ca.pem",
                       .governance = root / "governance.p7s",
                       .certificate = own / "cert.pem",
                       .private_key = own / "key.pem",
                       .permissions = own / "permissions.p7s"};
}

std::string ValidateIdentityName(const std::string& identity) {
  if (identity.empty() || identity.size() > kMaxIdentityLength) {
    return fmt::format("identity '{}' must have 1 to {} characters", identity, kMaxIdentityLength);
  }
  for (char c : identity) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (!ok)
      return fmt::format("identity '{}' may only use letters, digits, '_' and '-'", identity);
  }
  return {};
}

std::vector<std::string> MissingSecurityFiles(const SecurityFiles& files) {
  const std::pair<const char*, const std::filesystem::path*> wanted[] = {
      {"identity CA certificate", &files.identity_ca},
      {"permissions CA certificate", &files.permissions_ca},
      {"signed governance", &files.governance},
      {"identity certificate", &files.certificate},
      {"identity private key", &files.private_key},
      {"signed permissions", &files.permissions}};
  std::vector<std::string> missing;
  for (const auto& [what, path] : wanted) {
    if (access(path->c_str(), R_OK) != 0)
      missing.push_back(fmt::format("{} {}", what, path->string()));
  }
  return missing;
}

std::string SecurityConfigFragment(const SecurityFiles& files) {
  return fmt::format(
      "<CycloneDDS><Domain><Security>"
      "<Authentication>{}<IdentityCA>{}</IdentityCA><IdentityCertificate>{}</IdentityCertificate>"
      "<PrivateKey>{}</PrivateKey></Authentication>"
      "<AccessControl>{}<PermissionsCA>{}</PermissionsCA><Governance>{}</Governance>"
      "<Permissions>{}</Permissions></AccessControl>"
      "<Cryptographic>{}</Cryptographic>"
      "</Security></Domain></CycloneDDS>",
      PluginLibrary("dds_security_auth", "authentication"), FileUri(files.identity_ca),
      FileUri(files.certificate), FileUri(files.private_key),
      PluginLibrary("dds_security_ac", "access_control"), FileUri(files.permissions_ca),
      FileUri(files.governance), FileUri(files.permissions),
      PluginLibrary("dds_security_crypto", "crypto"));
}

}  // namespace handpick::dds
