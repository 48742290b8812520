// Runs a program with a pipe to its stdin, so a test can answer its prompts: wait until its
// output (stdout and stderr together) shows a text, then type a line. For guided CLI commands.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include "tests/support/process_run.h"

namespace handpick::testing {

class InteractiveProcess {
 public:
  // Starts `program`; throws std::runtime_error when it cannot be started.
  InteractiveProcess(const std::string& program, const std::vector<std::string>& args);
  ~InteractiveProcess();
  InteractiveProcess(const InteractiveProcess&) = delete;
  InteractiveProcess& operator=(const InteractiveProcess&) = delete;

  // Reads output until it holds `text` after everything already waited for; false on timeout
  // or when the program ended first.
  bool WaitFor(const std::string& text, std::chrono::milliseconds timeout);
  // Writes `line` and a newline to the program's stdin.
  void Send(const std::string& line);
  // Closes stdin, waits for the exit (killing it after `timeout`) and returns everything.
  ProcessResult Finish(std::chrono::milliseconds timeout);
  // All output so far, stdout and stderr interleaved as read.
  const std::string& output() const { return combined_; }

 private:
  bool ReadSome(int timeout_ms);

  pid_t pid_ = -1;
  int in_fd_ = -1;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::string out_;
  std::string err_;
  std::string combined_;
  std::size_t consumed_ = 0;  // WaitFor searches after this point
};

}  // namespace handpick::testing
