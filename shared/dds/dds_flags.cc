#include "shared/dds/dds_flags.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cctype>
#include <filesystem>

#include "handpick.h"
#include "shared/dds/security_files.h"
#include "shared/dds/security_participant.h"

namespace handpick::dds {
namespace {

// Cyclone's default port mapping (7400 + 250 * domain) runs out of UDP ports above 232.
constexpr std::uint32_t kMaxDomainId = 232;

std::string PeerFragment(const std::string& address) {
  return fmt::format(
      "<CycloneDDS><Domain><Discovery><Peers><Peer address=\"{}\"/></Peers></Discovery>"
      "</Domain></CycloneDDS>",
      address);
}

std::string ValidatePeer(const std::string& address) {
  if (address.find_first_of("<>\"&,") != std::string::npos) {
    return fmt::format("peer address '{}' contains a character not allowed in an address", address);
  }
  return {};
}

}  // namespace

std::string ValidateRobotId(const std::string& robot_id) {
  if (robot_id.empty() || robot_id.size() >= sizeof(handpick_RobotId)) {
    return fmt::format("robot id '{}' must have 1 to {} characters", robot_id,
                       sizeof(handpick_RobotId) - 1);
  }
  for (char c : robot_id) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (!ok)
      return fmt::format("robot id '{}' may only use letters, digits, '_' and '-'", robot_id);
  }
  return {};
}

void AddDdsFlags(CLI::App& app, DdsFlags& flags) {
  const std::string group = "DDS";
  app.add_option("--domain", flags.domain_id, "DDS domain id; programs that talk share it")
      ->envname("HANDPICK_DDS_DOMAIN")
      ->check(CLI::Range(std::uint32_t{0}, kMaxDomainId))
      ->capture_default_str()
      ->group(group);
  app.add_option("--dds-profile", flags.profile,
                 "Cyclone DDS XML profile (deploy/dds/lan.xml, wifi-unicast.xml, loopback.xml); "
                 "default: CYCLONEDDS_URI or Cyclone's defaults")
      ->envname("HANDPICK_DDS_PROFILE")
      ->check(CLI::ExistingFile)
      ->group(group);
  app.add_option("--dds-peer", flags.peers,
                 "unicast discovery peer (IP or host name), repeatable; for networks without "
                 "multicast")
      ->check(ValidatePeer)
      ->group(group);
  app.add_option("--robot-id", flags.robot_id, "which robot this program drives or watches")
      ->envname("HANDPICK_ROBOT_ID")
      ->check(ValidateRobotId)
      ->capture_default_str()
      ->group(group);
  app.add_option("--dds-security", flags.security_dir,
                 "DDS Security directory made by deploy/security/make-identities.sh: turns "
                 "authentication, access control and encryption on")
      ->envname("HANDPICK_SECURITY_DIR")
      ->group(group);
  app.add_option("--dds-identity", flags.identity,
                 "DDS Security identity this program runs as (operator, robot, monitor)")
      ->envname("HANDPICK_IDENTITY")
      ->check(ValidateIdentityName)
      ->group(group);
  // How the flags combine is a usage error too, found at parse time rather than when the
  // participant is created (which a program may do only after its other start-up work).
  app.final_callback([&flags] {
    if (const std::string problem = SecurityFlagsProblem(flags); !problem.empty()) {
      throw CLI::ValidationError(problem);
    }
  });
}

ParticipantOptions ToParticipantOptions(const DdsFlags& flags) {
  ParticipantOptions options;
  options.domain_id = flags.domain_id;
  std::vector<std::string> parts;
  if (!flags.profile.empty()) {
    parts.push_back("file://" + std::filesystem::absolute(flags.profile).string());
  }
  for (const std::string& peer : flags.peers) parts.push_back(PeerFragment(peer));
  if (!flags.security_dir.empty() && !ProfileConfiguresSecurity(flags.profile)) {
    parts.push_back(SecurityConfigFragment(SecurityFilesFor(flags.security_dir, flags.identity)));
  }
  options.config = fmt::format("{}", fmt::join(parts, ","));
  return options;
}

bool SecurityRequested(const DdsFlags& flags) {
  return !flags.security_dir.empty() || ProfileConfiguresSecurity(flags.profile);
}

Participant MakeParticipant(const DdsFlags& flags) {
  if (SecurityRequested(flags)) return MakeSecureParticipant(flags);
  RejectIdentityWithoutSecurity(flags);
  return Participant(ToParticipantOptions(flags));
}

}  // namespace handpick::dds
