// The harvest report as one self-contained HTML page: tiles with the day's totals, then the
// figures as inline SVG (picks per hour, failure reasons, time per fruit as histograms and over
// the day, phase durations, pick positions from above and the side, servo temperature and load).
// No script and no external fetch: it opens offline and can be mailed.
#pragma once

#include <cstdint>
#include <string>

#include "shared/harvest_log/harvest_figures.h"

namespace handpick::report {

struct ReportHeading {
  std::string source;  // the log file
  std::string span;    // "all rows" or "since ... until ..."
  std::int64_t generated_us = 0;
};

std::string ReportPage(const harvest_log::HarvestFigures& figures, const ReportHeading& heading);

}  // namespace handpick::report
