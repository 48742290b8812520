#include "tests/support/interactive_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include "tests/support/spawn.h"

namespace handpick::testing {
namespace {

using Clock = std::chrono::steady_clock;

void ClosePipeEnd(int* fd) {
  if (*fd >= 0) ::close(*fd);
  *fd = -1;
}

}  // namespace

InteractiveProcess::InteractiveProcess(const std::string& program,
                                       const std::vector<std::string>& args) {
  int in[2], out[2], err[2];
  MakePipe(in);
  MakePipe(out);
  MakePipe(err);
  try {
    pid_ =
        SpawnProgram(program, args, {.stdin_fd = in[0], .stdout_fd = out[1], .stderr_fd = err[1]});
  } catch (...) {
    for (const int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) ::close(fd);
    throw;
  }
  ::close(in[0]);
  ::close(out[1]);
  ::close(err[1]);
  in_fd_ = in[1];
  out_fd_ = out[0];
  err_fd_ = err[0];
  ::signal(SIGPIPE, SIG_IGN);  // a program that quit early must not kill the test on Send
}

InteractiveProcess::~InteractiveProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  for (int* fd : {&in_fd_, &out_fd_, &err_fd_}) ClosePipeEnd(fd);
}

bool InteractiveProcess::ReadSome(int timeout_ms) {
  pollfd fds[2] = {{out_fd_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
  if (out_fd_ < 0 && err_fd_ < 0) return false;
  const int ready = ::poll(fds, 2, timeout_ms);
  if (ready == 0) return false;
  if (ready < 0) return errno == EINTR;
  std::string* sinks[2] = {&out_, &err_};
  int* fds_owned[2] = {&out_fd_, &err_fd_};
  for (int i = 0; i < 2; ++i) {
    if (fds[i].fd < 0 || fds[i].revents == 0) continue;
    char buffer[4096];
    const ssize_t n = ::read(fds[i].fd, buffer, sizeof(buffer));
    if (n > 0) {
      sinks[i]->append(buffer, static_cast<std::size_t>(n));
      combined_.append(buffer, static_cast<std::size_t>(n));
    } else {
      ClosePipeEnd(fds_owned[i]);
    }
  }
  return true;
}

bool InteractiveProcess::WaitFor(const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    const std::size_t at = combined_.find(text, consumed_);
    if (at != std::string::npos) {
      consumed_ = at + text.size();
      return true;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0 || !ReadSome(static_cast<int>(left))) return false;
  }
}

void InteractiveProcess::Send(const std::string& line) {
  const std::string data = line + "\n";
  if (in_fd_ >= 0) [[maybe_unused]]
    const ssize_t n = ::write(in_fd_, data.data(), data.size());
}

ProcessResult InteractiveProcess::Finish(std::chrono::milliseconds timeout) {
  ClosePipeEnd(&in_fd_);
  const auto deadline = Clock::now() + timeout;
  ProcessResult result;
  while (out_fd_ >= 0 || err_fd_ >= 0) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      result.timed_out = true;
      ::kill(pid_, SIGKILL);
      break;
    }
    ReadSome(static_cast<int>(left));
  }
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  result.exit_code = ExitCodeOf(status);
  result.out = out_;
  result.err = err_;
  return result;
}

}  // namespace handpick::testing
