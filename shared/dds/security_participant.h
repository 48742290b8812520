// Creating a participant with DDS Security: checks the identity's files before Cyclone starts
// and turns Cyclone's refusal into one clear error naming identity, file and cause.
#pragma once

#include <string>

#include "shared/dds/dds_flags.h"
#include "shared/dds/participant.h"
#include "shared/dds/security_files.h"

namespace handpick::dds {

// What is wrong with how the flags combine (identity without --dds-security, security without an
// identity, an invalid identity name, a domain id the governance cannot cover), or "". A usage
// error: AddDdsFlags checks it when the command line is parsed.
std::string SecurityFlagsProblem(const DdsFlags& flags);

// The identity's files, after checking the flags (identity given and valid, domain id covered
// by the governance, every file present). Throws DdsError with what to do.
SecurityFiles CheckSecurityFlags(const DdsFlags& flags);

// True when the Cyclone profile `profile` (a file; "" = none) has its own <Security> section.
bool ProfileConfiguresSecurity(const std::string& profile);

// Throws DdsError when an identity is given without a security directory (a plain participant
// would silently ignore it).
void RejectIdentityWithoutSecurity(const DdsFlags& flags);

// The participant of MakeParticipant() when SecurityRequested(flags). Throws DdsError.
Participant MakeSecureParticipant(const DdsFlags& flags);

}  // namespace handpick::dds
