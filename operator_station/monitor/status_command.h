// `handpick-monitor status`: the state of every robot on the domain, live or once.
#pragma once

#include <ostream>
#include <string>

#include "shared/dds/participant.h"

namespace handpick::monitor {

struct StatusOptions {
  std::string robot_id;    // only this robot; "" = every robot
  bool once = false;       // print the current status of each robot and exit
  double timeout_s = 5.0;  // --once: longest wait for the statuses
  bool redraw = false;     // live: redraw a table ~5 Hz (a terminal) instead of a line per change
  bool json = false;       // one JSON object per robot and line instead of the table (no redraw)
};

// --once: 0 when a status arrived (of `robot_id`, if given), 1 with a hint on stderr if not.
// Live: runs until SIGINT/SIGTERM, then 0; 1 on a DDS failure.
int RunStatus(const dds::Participant& participant, const StatusOptions& options, std::ostream& out);

}  // namespace handpick::monitor
