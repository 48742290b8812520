// Makes the DDS Security refusals Cyclone reports about remote participants visible as clear
// lines of ours (logger "dds.security"), next to Cyclone's own messages.
#pragma once

#include <string>
#include <string_view>

namespace handpick::dds {

// Installs (once per process) a Cyclone log sink that adds, after each security refusal Cyclone
// logs, one explaining line (at most one per second per kind of refusal). The sink replaces
// Cyclone's default one: `forward_to_stderr` writes every Cyclone message to stderr as that
// did; pass false when the profile already traces warnings to stderr (all of deploy/dds/ do),
// which would print each message twice. Start-up only.
void InstallSecurityRefusalLog(bool forward_to_stderr);

// The explaining line for one Cyclone log message (without its header), or "" when the
// message is not a security refusal. Pure; allocates.
std::string ExplainSecurityRefusal(std::string_view cyclone_message);

}  // namespace handpick::dds
