// The handpick-monitor command line: subcommands status, echo and stats over the common and
// DDS flags, run through app::RunProgram (exit codes of shared/app/program.h).
#pragma once

namespace handpick::monitor {

// The whole program; main() only calls this. Returns the exit code.
int RunMonitorProgram(int argc, char** argv);

}  // namespace handpick::monitor
