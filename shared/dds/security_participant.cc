#include "shared/dds/security_participant.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <stdlib.h>

#include <fstream>
#include <sstream>

#include "shared/dds/security_diagnosis.h"
#include "shared/dds/security_identity_registry.h"
#include "shared/dds/security_refusal_log.h"
#include "shared/dds/status.h"
#include "shared/logging/logging.h"

namespace handpick::dds {
namespace {

[[noreturn]] void ThrowSecurityError(const std::string& what) {
  throw DdsError(what, DDS_RETCODE_PRECONDITION_NOT_MET);
}

// Lets a profile's ${HANDPICK_SECURITY_DIR} / ${HANDPICK_IDENTITY} expand to the same files as
// the flags (Cyclone expands them when the domain is created, in this process). Only then:
// child processes inherit the environment, and would otherwise take on this identity.
void ExportSecurityEnvironment(const SecurityFiles& files, const DdsFlags& flags) {
  if (!ProfileConfiguresSecurity(flags.profile)) return;
  const std::string dir = std::filesystem::absolute(flags.security_dir).string();
  setenv("HANDPICK_SECURITY_DIR", dir.c_str(), 1);
  setenv("HANDPICK_IDENTITY", files.identity.c_str(), 1);
}

std::string ProfileText(const std::string& profile) {
  if (profile.empty()) return {};
  std::ifstream in(profile);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

bool ProfileConfiguresSecurity(const std::string& profile) {
  return ProfileText(profile).find("<Security") != std::string::npos;
}

std::string SecurityFlagsProblem(const DdsFlags& flags) {
  if (!SecurityRequested(flags)) {
    if (flags.identity.empty()) return {};
    return fmt::format(
        "--dds-identity {} (or HANDPICK_IDENTITY) needs --dds-security DIR (or "
        "HANDPICK_SECURITY_DIR) with that identity's files; without it DDS Security stays off",
        flags.identity);
  }
  if (flags.security_dir.empty()) {
    return fmt::format(
        "the DDS profile {} turns DDS Security on, but no security directory is given; pass "
        "--dds-security DIR --dds-identity NAME (or set HANDPICK_SECURITY_DIR and "
        "HANDPICK_IDENTITY)",
        flags.profile);
  }
  if (flags.identity.empty()) {
    return "--dds-security needs --dds-identity NAME (or HANDPICK_IDENTITY): which identity of " +
           flags.security_dir + " this program runs as (operator, robot or monitor)";
  }
  if (const std::string bad = ValidateIdentityName(flags.identity); !bad.empty()) {
    return "--dds-identity: " + bad;
  }
  if (flags.domain_id > kMaxSecureDomainId) {
    return fmt::format(
        "--domain {} is above {}, the highest domain id DDS Security governance can cover; pick "
        "a lower domain id",
        flags.domain_id, kMaxSecureDomainId);
  }
  return {};
}

SecurityFiles CheckSecurityFlags(const DdsFlags& flags) {
  if (const std::string problem = SecurityFlagsProblem(flags); !problem.empty()) {
    ThrowSecurityError(problem);
  }
  SecurityFiles files = SecurityFilesFor(flags.security_dir, flags.identity);
  if (const auto missing = MissingSecurityFiles(files); !missing.empty()) {
    ThrowSecurityError(fmt::format(
        "DDS Security files of identity '{}' are missing or unreadable: {}; make them with "
        "deploy/security/make-identities.sh --out {} and copy them as deploy/security/README.md "
        "says",
        flags.identity, fmt::join(missing, "; "), flags.security_dir));
  }
  return files;
}

void RejectIdentityWithoutSecurity(const DdsFlags& flags) {
  if (SecurityRequested(flags)) return;
  if (const std::string problem = SecurityFlagsProblem(flags); !problem.empty()) {
    ThrowSecurityError(problem);
  }
}

Participant MakeSecureParticipant(const DdsFlags& flags) {
  const SecurityFiles files = CheckSecurityFlags(flags);
  ExportSecurityEnvironment(files, flags);
  // Cyclone writes its own warnings to stderr only when the profile traces there.
  InstallSecurityRefusalLog(ProfileText(flags.profile).find("<OutputFile>stderr") ==
                            std::string::npos);
  const auto log = logging::Get("dds.security");
  try {
    Participant participant(ToParticipantOptions(flags));
    RememberParticipantIdentity(participant.handle(), files.identity);
    log->info("DDS Security on: identity '{}' ({}), domain {}", files.identity,
              files.certificate.string(), flags.domain_id);
    return participant;
  } catch (const DdsError& error) {
    const std::string why = DiagnoseSecureParticipantFailure(files, flags.domain_id);
    log->error("DDS Security refused identity '{}' on domain {}: {}", files.identity,
               flags.domain_id, why);
    throw DdsError(fmt::format("cannot create a secure DDS participant as identity '{}' on "
                               "domain {}: {} (Cyclone: {})",
                               files.identity, flags.domain_id, why, error.what()),
                   error.code());
  }
}

}  // namespace handpick::dds
