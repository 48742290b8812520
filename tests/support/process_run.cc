#include "tests/support/process_run.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include "tests/support/spawn.h"

namespace handpick::testing {
namespace {

using Clock = std::chrono::steady_clock;

// Reads both pipes until both close or `deadline`; false on timeout.
bool Drain(int out_fd, int err_fd, ProcessResult& result, Clock::time_point deadline) {
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_count = 2;
  while (open_count > 0) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    if (poll(fds, 2, static_cast<int>(left)) < 0 && errno != EINTR) return false;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = read(fds[i].fd, buffer, sizeof(buffer));
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else {
        fds[i].fd = -1;
        --open_count;
      }
    }
  }
  return true;
}

int WaitExit(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return ExitCodeOf(status);
}

}  // namespace

ProcessResult RunProcess(const std::string& program, const std::vector<std::string>& args,
                         std::chrono::milliseconds timeout) {
  int out[2];
  int err[2];
  MakePipe(out);
  MakePipe(err);
  const pid_t pid = SpawnProgram(program, args, {.stdout_fd = out[1], .stderr_fd = err[1]});
  close(out[1]);
  close(err[1]);
  ProcessResult result;
  result.timed_out = !Drain(out[0], err[0], result, Clock::now() + timeout);
  if (result.timed_out) kill(pid, SIGKILL);
  result.exit_code = WaitExit(pid);
  close(out[0]);
  close(err[0]);
  return result;
}

}  // namespace handpick::testing
