#include "shared/dds/participant.h"

#include <fmt/format.h>

#include <map>
#include <mutex>

#include "shared/dds/security_identity_registry.h"
#include "shared/dds/status.h"

namespace handpick::dds {
namespace {

// Domains this process created from a configuration, shared by its participants.
struct DomainEntry {
  dds_entity_t handle = 0;
  std::string config;
  int participants = 0;
};

std::mutex& DomainRegistryMutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<std::uint32_t, DomainEntry>& Registry() {
  static std::map<std::uint32_t, DomainEntry> domains;
  return domains;
}

// Creates (or joins) the configured domain; returns true when the caller holds a reference.
bool AcquireDomain(const ParticipantOptions& options) {
  std::lock_guard lock(DomainRegistryMutex());
  auto& domains = Registry();
  auto it = domains.find(options.domain_id);
  if (it != domains.end()) {
    if (!options.config.empty() && options.config != it->second.config) {
      throw DdsError(fmt::format("DDS domain {} is already configured differently in this "
                                 "process; use one profile per domain id per process",
                                 options.domain_id),
                     DDS_RETCODE_PRECONDITION_NOT_MET);
    }
    ++it->second.participants;
    return true;
  }
  if (options.config.empty()) return false;
  const dds_entity_t domain = ThrowIfError(
      dds_create_domain(options.domain_id, options.config.c_str()),
      fmt::format("cannot create DDS domain {} from the configuration", options.domain_id),
      "check the --dds-profile file (Cyclone prints the offending element above) and that no "
      "participant of this process already uses that domain id");
  domains[options.domain_id] = DomainEntry{domain, options.config, 1};
  return true;
}

void ReleaseDomain(std::uint32_t domain_id) {
  std::lock_guard lock(DomainRegistryMutex());
  auto& domains = Registry();
  auto it = domains.find(domain_id);
  if (it == domains.end() || --it->second.participants > 0) return;
  dds_delete(it->second.handle);
  domains.erase(it);
}

}  // namespace

Participant::Participant(const ParticipantOptions& options)
    : domain_id_(options.domain_id), holds_domain_(AcquireDomain(options)) {
  const dds_entity_t handle = dds_create_participant(options.domain_id, nullptr, nullptr);
  if (handle < 0) {
    if (holds_domain_) ReleaseDomain(domain_id_);
    ThrowIfError(handle, fmt::format("cannot create a DDS participant on domain {}", domain_id_),
                 "check CYCLONEDDS_URI / --dds-profile and that a network interface is up");
  }
  entity_ = Entity(handle);
}

Participant::~Participant() {
  const bool had_participant = entity_.valid();
  if (had_participant) ForgetParticipantIdentity(entity_.get());
  entity_ = Entity();
  if (had_participant && holds_domain_) ReleaseDomain(domain_id_);
}

}  // namespace handpick::dds
