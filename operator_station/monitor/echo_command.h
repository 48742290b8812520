// `handpick-monitor echo TOPIC`: prints the samples of one topic as they arrive.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "shared/dds/participant.h"
#include "shared/wire/topic_catalog.h"

namespace handpick::monitor {

struct EchoOptions {
  wire::TopicId topic = wire::TopicId::kRobotStatus;
  bool json = false;        // one JSON object per line instead of readable blocks
  std::uint64_t count = 0;  // stop after this many samples; 0 = until SIGINT/SIGTERM
  std::string robot_id;     // only this robot; "" = every robot
};

// Reads until `count` samples were printed or a stop signal; exit code (0 ok, 1 DDS failure).
// Status and event topics start with the history a late joiner receives (transient-local).
int RunEcho(const dds::Participant& participant, const EchoOptions& options, std::ostream& out);

}  // namespace handpick::monitor
