// The DDS command-line flags every handpick program takes, and the participant they describe.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/dds/participant.h"

namespace handpick::dds {

struct DdsFlags {
  std::uint32_t domain_id = 0;     // --domain N (env HANDPICK_DDS_DOMAIN), 0..232
  std::string profile;             // --dds-profile FILE (env HANDPICK_DDS_PROFILE): Cyclone XML
  std::vector<std::string> peers;  // --dds-peer ADDR, repeatable: unicast discovery peers
  std::string robot_id = "arm1";   // --robot-id ID (env HANDPICK_ROBOT_ID)
};

// Adds --domain, --dds-profile, --dds-peer and --robot-id to `app` (in a "DDS" group).
void AddDdsFlags(CLI::App& app, DdsFlags& flags);

// The participant options the flags describe: the profile as a file:// URI, then one XML
// fragment per peer (Cyclone merges them). Pure; for tests and logs.
ParticipantOptions ToParticipantOptions(const DdsFlags& flags);

// Checks a robot id: 1..31 characters of [A-Za-z0-9_-]. Returns "" or what is wrong.
std::string ValidateRobotId(const std::string& robot_id);

// Creates the participant (start-up; throws DdsError with what to do).
Participant MakeParticipant(const DdsFlags& flags);

}  // namespace handpick::dds
