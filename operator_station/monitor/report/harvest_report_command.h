// `handpick-monitor report DB`: the harvest log's figures as one HTML page (--out, default
// harvest-report.html), or as JSON / CSV (--json, --csv; on stdout unless --out is given).
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

namespace handpick::report {

struct ReportFlags {
  std::string db;
  std::string since;
  std::string until;
  std::string robot;
  std::string out;
  bool json = false;
  bool csv = false;
};

CLI::App* AddReportCommand(CLI::App& app, ReportFlags& flags);

// Returns the exit code; a missing, damaged or newer log, a bad time or an unwritable output is
// one clear line on stderr.
int RunReportCommand(const ReportFlags& flags, std::ostream& out);

}  // namespace handpick::report
