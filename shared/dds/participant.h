// A DDS domain participant, optionally on a domain configured by a Cyclone XML profile.
#pragma once

#include <cstdint>
#include <string>

#include "shared/dds/entity.h"

namespace handpick::dds {

struct ParticipantOptions {
  // DDS domain id, 0..232 (Cyclone's default port mapping allows no more).
  std::uint32_t domain_id = 0;
  // Cyclone configuration: XML fragments and/or file:// URIs, comma separated (see
  // deploy/dds/). Empty: CYCLONEDDS_URI from the environment, or Cyclone's defaults.
  std::string config;
};

// Owns one participant. Participants of one process on one domain share that domain's
// configuration: a second participant with a different `config` on the same domain id
// throws. Constructors throw DdsError with what to do; nothing else throws.
class Participant {
 public:
  explicit Participant(const ParticipantOptions& options = {});
  ~Participant();
  Participant(Participant&&) noexcept = default;
  Participant& operator=(Participant&&) = delete;  // would drop the old domain reference

  dds_entity_t handle() const { return entity_.get(); }
  std::uint32_t domain_id() const { return domain_id_; }

 private:
  std::uint32_t domain_id_ = 0;
  bool holds_domain_ = false;
  Entity entity_;
};

}  // namespace handpick::dds
