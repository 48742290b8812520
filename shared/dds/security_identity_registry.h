// Which DDS Security identity each secure participant of this process runs as, so that a
// reader or writer the permissions refuse can be explained by identity and topic.
#pragma once

#include <dds/dds.h>

#include <optional>
#include <string>
#include <string_view>

namespace handpick::dds {

enum class EndpointKind { kWriter, kReader };

// Records that `participant` authenticated as `identity` (start-up; thread-safe).
void RememberParticipantIdentity(dds_entity_t participant, const std::string& identity);
// Forgets `participant` (when it is deleted); no effect for a plain participant.
void ForgetParticipantIdentity(dds_entity_t participant);
// The identity of `participant`, or nullopt for a participant without DDS Security.
std::optional<std::string> IdentityOf(dds_entity_t participant);

// Why creating a `kind` endpoint on `topic` failed with DDS_RETCODE_NOT_ALLOWED_BY_SECURITY,
// e.g. "permissions of identity 'monitor' do not allow publishing handpick_operator_command;
// ...", with what to do. Allocates; for start-up errors.
std::string DescribeEndpointRefusal(dds_entity_t participant, std::string_view topic,
                                    EndpointKind kind);

}  // namespace handpick::dds
