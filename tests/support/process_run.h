// Runs a program to completion with its stdout and stderr captured separately (stdin is
// /dev/null), killing it if it outlives a timeout. For tests of command-line programs.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace handpick::testing {

struct ProcessResult {
  int exit_code = -1;  // the exit code, or 128 + signal
  bool timed_out = false;
  std::string out;
  std::string err;
};

// Throws std::runtime_error when the program cannot be started.
ProcessResult RunProcess(const std::string& program, const std::vector<std::string>& args,
                         std::chrono::milliseconds timeout);

}  // namespace handpick::testing
