#include "shared/web/access_setup.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <stdexcept>

namespace handpick::web {
namespace {

std::string ThisHostName() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0) return {};
  return name.data();
}

std::vector<std::string> Ipv4Addresses() {
  std::vector<std::string> addresses;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return addresses;
  for (const ifaddrs* entry = list; entry != nullptr; entry = entry->ifa_next) {
    if (entry->ifa_addr == nullptr || entry->ifa_addr->sa_family != AF_INET) continue;
    std::array<char, INET_ADDRSTRLEN> text{};
    const auto* ip = reinterpret_cast<const sockaddr_in*>(entry->ifa_addr);
    if (inet_ntop(AF_INET, &ip->sin_addr, text.data(), text.size()) != nullptr) {
      addresses.emplace_back(text.data());
    }
  }
  freeifaddrs(list);
  return addresses;
}

void AddUnique(std::vector<std::string>& list, const std::string& item) {
  if (!item.empty() && std::find(list.begin(), list.end(), item) == list.end()) {
    list.push_back(item);
  }
}

// This machine's host name, with and without .local (mDNS), as a browser on the LAN may use it.
void AddThisHost(std::vector<std::string>& names) {
  const std::string host = ThisHostName();
  AddUnique(names, host);
  if (!host.empty()) AddUnique(names, host + ".local");
}

// The names a self-signed certificate is made for: this machine by every name a browser on the
// LAN may use.
std::vector<std::string> CertificateNames(const AccessSettings& settings) {
  std::vector<std::string> names{"localhost", "127.0.0.1"};
  AddThisHost(names);
  for (const std::string& name : settings.host_names) AddUnique(names, name);
  for (const std::string& address : Ipv4Addresses()) AddUnique(names, address);
  if (settings.bind_address != "0.0.0.0") AddUnique(names, settings.bind_address);
  return names;
}

std::optional<TlsFiles> TlsFor(const AccessSettings& settings, bool beyond_loopback) {
  if (settings.tls_files) return settings.tls_files;
  if (!beyond_loopback) return std::nullopt;
  try {
    return EnsureSelfSignedCertificate(settings.certificate_folder, CertificateNames(settings));
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument("serving on " + settings.bind_address +
                                " (beyond this machine) needs TLS, and " + e.what() +
                                "; or bind to 127.0.0.1");
  }
}

}  // namespace

PreparedAccess PrepareAccess(const AccessSettings& settings) {
  const bool beyond_loopback = !IsLoopbackAddress(settings.bind_address);
  PreparedAccess access;
  access.policy.allow_missing_origin = settings.allow_missing_origin;
  access.policy.extra_origins = settings.extra_origins;
  access.policy.host_names = settings.host_names;
  AddThisHost(access.policy.host_names);
  if (beyond_loopback || settings.token_on_loopback) access.policy.token = NewAccessToken();
  access.tls = TlsFor(settings, beyond_loopback);
  if (access.tls) {
    try {
      access.fingerprint = CertificateFingerprint(access.tls->certificate_file);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(std::string(e.what()) +
                                  "; name a PEM certificate and key in the configuration");
    }
  }
  return access;
}

std::vector<std::string> OpenUrls(const PreparedAccess& access, const std::string& bind_address,
                                  std::uint16_t port, UrlKind kind) {
  std::vector<std::string> hosts;
  if (bind_address == "0.0.0.0" || bind_address == "::") {
    hosts = Ipv4Addresses();
  } else if (bind_address.find(':') != std::string::npos) {
    hosts.push_back("[" + bind_address + "]");  // an IPv6 address in a URL
  } else {
    hosts.push_back(bind_address);
  }
  const bool page = kind == UrlKind::kPage;
  const std::string scheme =
      page ? (access.tls ? "https://" : "http://") : (access.tls ? "wss://" : "ws://");
  const std::string token = access.policy.token.empty()
                                ? std::string()
                                : (page ? "#token=" : "?token=") + access.policy.token;
  std::vector<std::string> urls;
  for (const std::string& host : hosts) {
    urls.push_back(scheme + host + ":" + std::to_string(port) + "/" + token);
  }
  return urls;
}

void AnnounceUrls(std::ostream& out, std::string_view what, const std::vector<std::string>& urls,
                  const PreparedAccess& access) {
  for (const std::string& url : urls) out << what << ": " << url << "\n";
  if (!access.fingerprint.empty()) {
    out << what << ": TLS certificate " << access.fingerprint
        << " (accept it in the browser only if it shows the same)\n";
  }
  out << std::flush;
}

}  // namespace handpick::web
