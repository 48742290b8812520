// Runs a program to completion for convention checks: its exit code, stdout and stderr apart.
#pragma once

#include <string>
#include <vector>

namespace handpick::packaging_testing {

struct ProgramOutput {
  int exit_code = -1;  // exit status, 128 + signal, or -1 if it could not start
  std::string out;     // everything written to stdout
  std::string err;     // everything written to stderr
};

// Runs `program` with `args` (argv[0] excluded), stdin from /dev/null, and waits for it.
ProgramOutput RunToCompletion(const std::string& program, const std::vector<std::string>& args);

}  // namespace handpick::packaging_testing
