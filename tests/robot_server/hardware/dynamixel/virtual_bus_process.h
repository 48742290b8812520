// handpick-virtual-bus as a separate process for the tests of handpick-dxl: started on a pty
// link with a control socket, commands sent like `socat - UNIX-CONNECT:PATH` would.
#pragma once

#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/built_program.h"

namespace handpick::testing {

class VirtualBusProcess {
 public:
  // Serves `servos` (handpick-virtual-bus --servos) in a fresh folder under /tmp named for
  // `tag`; `extra` are more flags (e.g. --emulate-baud). Returns once the pty is served.
  VirtualBusProcess(const std::string& tag, const std::string& servos,
                    const std::vector<std::string>& extra = {})
      : dir_(std::filesystem::temp_directory_path() / (tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
    const std::string program = BuiltProgram("robot_server/tools/virtual_bus/handpick-virtual-bus");
    std::vector<std::string> args = {program, "--link",    link(),   "--servos",
                                     servos,  "--control", control()};
    args.insert(args.end(), extra.begin(), extra.end());
    int out[2];
    if (::pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(program.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    char line[256] = {};
    const ssize_t n = ::read(out[0], line, sizeof(line) - 1);  // the pty path, once serving
    ::close(out[0]);
    if (n <= 0) throw std::runtime_error("handpick-virtual-bus printed no pty path");
  }
  ~VirtualBusProcess() {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    std::filesystem::remove_all(dir_);
  }
  VirtualBusProcess(const VirtualBusProcess&) = delete;
  VirtualBusProcess& operator=(const VirtualBusProcess&) = delete;

  std::string link() const { return (dir_ / "tty").string(); }
  std::string control() const { return (dir_ / "control").string(); }
  const std::filesystem::path& dir() const { return dir_; }

  // Sends one control command and returns the answer ("ok", "error: …", or the status report).
  std::string Command(const std::string& line) const {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, control().c_str(), sizeof(address.sun_path) - 1);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
      ::close(fd);
      return "error: cannot connect to the control socket";
    }
    const std::string request = line + "\n";
    [[maybe_unused]] const ssize_t sent = ::write(fd, request.data(), request.size());
    std::string answer;
    char buffer[4096];
    // The status report ends with "ok"; every other answer is one line.
    while (answer.empty() || answer.back() != '\n' ||
           (line == "status" && answer.find("\nok\n") == std::string::npos &&
            answer.rfind("ok\n", 0) != 0)) {
      const ssize_t n = ::read(fd, buffer, sizeof(buffer));
      if (n <= 0) break;
      answer.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fd);
    return answer;
  }

 private:
  std::filesystem::path dir_;
  pid_t pid_ = -1;
};

}  // namespace handpick::testing
