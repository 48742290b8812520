// `handpick-monitor replay FILE.mcap`: republishes the recorded telemetry on DDS at the
// recorded pace (scaled by --rate), optionally looping. Commands, gestures and targets are
// only republished with --with-commands, since they would drive any robot on the domain.
#pragma once

#include <functional>
#include <string>

#include "shared/dds/participant.h"

namespace handpick::recording {

struct ReplayOptions {
  std::string path;
  double rate = 1.0;  // 2 = twice as fast
  bool loop = false;
  bool with_commands = false;
};

// Replays until the file ends (or, with loop, until `stop_requested()`); returns an exit code.
int RunReplay(const dds::Participant& participant, const ReplayOptions& options,
              const std::function<bool()>& stop_requested);

}  // namespace handpick::recording
