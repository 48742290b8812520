#include "shared/dds/security_refusal_log.h"

#include <dds/dds.h>
#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <mutex>
#include <optional>

#include "shared/logging/logging.h"

namespace handpick::dds {
namespace {

enum class Refusal { kUntrustedCertificate, kHandshakeFailed, kCount };

bool Contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

// The text after "subject: " up to '(' or the end, e.g. "/O=handpick/CN=robot".
std::string_view SubjectIn(std::string_view message) {
  constexpr std::string_view kSubject = "subject: ";
  const auto at = message.find(kSubject);
  if (at == std::string_view::npos) return "?";
  const std::string_view rest = message.substr(at + kSubject.size());
  return rest.substr(0, rest.find_first_of("(\n"));
}

std::optional<Refusal> Classify(std::string_view message) {
  if (Contains(message, "handshake") && Contains(message, "Certificate not valid")) {
    return Refusal::kUntrustedCertificate;
  }
  if (Contains(message, "andshake") && Contains(message, "failed"))
    return Refusal::kHandshakeFailed;
  return std::nullopt;
}

void WriteAndExplain(void* forward_to_stderr, const dds_log_data_t* data) {
  // Like Cyclone's default sink: the header sits just before the message.
  if (forward_to_stderr != nullptr) {
    std::fwrite(data->message - data->hdrsize, 1, data->hdrsize + data->size, stderr);
  }
  const std::string_view text(data->message, data->size);
  const std::optional<Refusal> kind = Classify(text);
  if (!kind) return;
  static std::mutex mutex;
  static std::array<logging::LogThrottle, static_cast<std::size_t>(Refusal::kCount)> throttles{
      logging::LogThrottle(std::chrono::seconds(1)), logging::LogThrottle(std::chrono::seconds(1))};
  std::lock_guard lock(mutex);
  if (!throttles[static_cast<std::size_t>(*kind)].Allow(std::chrono::steady_clock::now())) return;
  logging::Get("dds.security")->warn("{}", ExplainSecurityRefusal(text));
}

}  // namespace

std::string ExplainSecurityRefusal(std::string_view cyclone_message) {
  const std::optional<Refusal> kind = Classify(cyclone_message);
  if (!kind) return {};
  switch (*kind) {
    case Refusal::kUntrustedCertificate:
      return fmt::format(
          "DDS Security refused peer '{}': its certificate is not issued by this program's "
          "identity CA, so nothing is exchanged with it; if the peer is one of ours, both sides "
          "need the same identity_ca.pem (deploy/security/README.md)",
          SubjectIn(cyclone_message));
    case Refusal::kHandshakeFailed:
      return fmt::format(
          "DDS Security handshake with a peer failed, so nothing is exchanged with it; check "
          "that both sides use the same identity_ca.pem, permissions_ca.pem and governance.p7s "
          "(Cyclone: {})",
          cyclone_message.substr(0, cyclone_message.find('\n')));
    case Refusal::kCount:
      break;
  }
  return {};
}

void InstallSecurityRefusalLog(bool forward_to_stderr) {
  static std::once_flag installed;
  static int forward_marker = 0;
  std::call_once(installed, [&] {
    dds_set_log_sink(WriteAndExplain, forward_to_stderr ? &forward_marker : nullptr);
  });
}

}  // namespace handpick::dds
