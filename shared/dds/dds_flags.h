// The DDS command-line flags every handpick program takes, and the participant they describe.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shared/app/cli_fwd.h"
#include "shared/dds/participant.h"

namespace handpick::dds {

struct DdsFlags {
  std::uint32_t domain_id = 0;     // --domain N (env HANDPICK_DDS_DOMAIN), 0..232
  std::string profile;             // --dds-profile FILE (env HANDPICK_DDS_PROFILE): Cyclone XML
  std::vector<std::string> peers;  // --dds-peer ADDR, repeatable: unicast discovery peers
  std::string robot_id = "arm1";   // --robot-id ID (env HANDPICK_ROBOT_ID)
  // --dds-security DIR (env HANDPICK_SECURITY_DIR): files of deploy/security/make-identities.sh;
  // empty = DDS Security off (unless the profile itself configures it).
  std::string security_dir;
  std::string identity;  // --dds-identity NAME (env HANDPICK_IDENTITY): operator, robot, ...
};

// Adds --domain, --dds-profile, --dds-peer, --robot-id, --dds-security and --dds-identity to
// `app` (in a "DDS" group); flags that do not fit together (SecurityFlagsProblem) fail the parse.
void AddDdsFlags(CLI::App& app, DdsFlags& flags);

// The participant options the flags describe: the profile as a file:// URI, then one XML
// fragment per peer, then (with --dds-security, unless the profile has its own <Security>) the
// Security fragment of the identity (Cyclone merges them). For tests and logs; reads the
// profile file only to look for <Security>.
ParticipantOptions ToParticipantOptions(const DdsFlags& flags);

// Checks a robot id: 1..31 characters of [A-Za-z0-9_-]. Returns "" or what is wrong.
std::string ValidateRobotId(const std::string& robot_id);

// True when the flags or the profile turn DDS Security on.
bool SecurityRequested(const DdsFlags& flags);

// Creates the participant (start-up; throws DdsError with what to do). With DDS Security it
// first checks that every file of the identity exists (naming the missing ones and the command
// that makes them), and explains a refused participant by identity, file and likely cause.
Participant MakeParticipant(const DdsFlags& flags);

}  // namespace handpick::dds
