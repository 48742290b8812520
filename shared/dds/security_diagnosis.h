// Explains why Cyclone refused to create a secure participant, by checking the identity's
// files with OpenSSL the way the builtin plugins do (start-up only; allocates, may be slow).
#pragma once

#include <cstdint>
#include <string>

#include "shared/dds/security_files.h"

namespace handpick::dds {

// What is wrong with `files` for a participant on `domain_id` and what to do, in one line;
// names the offending file. Falls back to the causes the files alone cannot show (subject
// name not granted, validity passed, domain not covered).
std::string DiagnoseSecureParticipantFailure(const SecurityFiles& files, std::uint32_t domain_id);

// "" when `certificate` was issued by `ca` and is valid now; otherwise OpenSSL's reason.
std::string CheckCertificateIssuedBy(const std::filesystem::path& certificate,
                                     const std::filesystem::path& ca);

// "" when the S/MIME document `signed_document` verifies against `ca`; otherwise the reason.
std::string CheckSignedBy(const std::filesystem::path& signed_document,
                          const std::filesystem::path& ca);

}  // namespace handpick::dds
