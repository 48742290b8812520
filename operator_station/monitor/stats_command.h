// `handpick-monitor stats`: latency, rates, picks and faults per robot over a window.
#pragma once

#include <ostream>
#include <string>

#include "shared/dds/participant.h"

namespace handpick::monitor {

struct StatsOptions {
  double seconds = 10.0;  // length of the window
  bool json = false;      // one JSON object (stats_report.h) instead of text
  std::string robot_id;   // only this robot; "" = every robot
};

// Listens for `seconds` (less if SIGINT/SIGTERM arrives), then prints the report. Counts only
// what happens during the window (the event history of late joiners is not replayed).
// 0 when something was received, 1 when nothing was (the report is printed anyway).
int RunStats(const dds::Participant& participant, const StatsOptions& options, std::ostream& out);

}  // namespace handpick::monitor
