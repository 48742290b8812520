#include "shared/dds/security_identity_registry.h"

#include <fmt/format.h>

#include <map>
#include <mutex>

namespace handpick::dds {
namespace {

std::mutex& IdentityRegistryMutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<dds_entity_t, std::string>& Identities() {
  static std::map<dds_entity_t, std::string> identities;
  return identities;
}

}  // namespace

void RememberParticipantIdentity(dds_entity_t participant, const std::string& identity) {
  std::lock_guard lock(IdentityRegistryMutex());
  Identities()[participant] = identity;
}

void ForgetParticipantIdentity(dds_entity_t participant) {
  std::lock_guard lock(IdentityRegistryMutex());
  Identities().erase(participant);
}

std::optional<std::string> IdentityOf(dds_entity_t participant) {
  std::lock_guard lock(IdentityRegistryMutex());
  const auto it = Identities().find(participant);
  if (it == Identities().end()) return std::nullopt;
  return it->second;
}

std::string DescribeEndpointRefusal(dds_entity_t participant, std::string_view topic,
                                    EndpointKind kind) {
  const char* action = kind == EndpointKind::kWriter ? "publishing" : "subscribing to";
  const std::optional<std::string> identity = IdentityOf(participant);
  if (!identity) {
    return fmt::format(
        "DDS Security does not allow {} {} on this participant; check the governance and "
        "permissions of the --dds-profile in use",
        action, topic);
  }
  return fmt::format(
      "permissions of identity '{}' do not allow {} {}; run this program as an identity whose "
      "permissions grant it (see deploy/security/README.md), or grant it and re-sign with "
      "deploy/security/make-identities.sh",
      *identity, action, topic);
}

}  // namespace handpick::dds
