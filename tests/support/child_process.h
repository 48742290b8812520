// A child program started for a multi-process test: its stdout is read line by line, its
// stdin is a pipe the test can close (the child's cue to exit), and it is killed if still
// running when this object goes away.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace handpick::testing {

class ChildProcess {
 public:
  // Starts `program` with `args` (argv[0] excluded); throws std::runtime_error on failure.
  ChildProcess(const std::string& program, const std::vector<std::string>& args);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reads stdout until a line equal to `line` or `timeout`; false on timeout or EOF.
  bool WaitForLine(const std::string& line, std::chrono::milliseconds timeout);
  // The next stdout line (without '\n'), or nullopt on timeout or EOF.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);
  // Closes the child's stdin.
  void CloseStdin();
  // Sends `signal` (e.g. SIGKILL).
  void Signal(int signal) const;
  // Waits up to `timeout` for the exit; the exit code, 128 + signal, or nullopt if running.
  std::optional<int> WaitForExit(std::chrono::milliseconds timeout);
  pid_t pid() const { return pid_; }
  // Everything read from stdout so far (for failure messages).
  const std::string& output() const { return output_; }

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  std::string output_;
  std::size_t scanned_ = 0;
  std::optional<int> exit_code_;
};

}  // namespace handpick::testing
