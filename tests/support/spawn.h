// Starting a program for a test: one home for posix_spawn, the argument vector and the pipes,
// shared by RunProcess, ChildProcess and InteractiveProcess.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace handpick::testing {

// Descriptors of this process that become the program's standard streams.
struct SpawnStreams {
  int stdin_fd = -1;   // -1: /dev/null
  int stdout_fd = -1;  // -1: this process's own stdout
  int stderr_fd = -1;  // -1: this process's own stderr
};

// Starts `program` with `args` (argv[0] excluded) and this process's environment; its pid.
// Throws std::runtime_error naming the program when it cannot be started.
pid_t SpawnProgram(const std::string& program, const std::vector<std::string>& args,
                   const SpawnStreams& streams);

// A pipe whose two ends are closed in every program started afterwards (the child keeps only
// the end dup'ed onto its stream); throws std::runtime_error on failure.
void MakePipe(int fds[2]);

// A waitpid status as a shell reports it: the exit code, or 128 + the signal.
int ExitCodeOf(int wait_status);

}  // namespace handpick::testing
