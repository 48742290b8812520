// Running the host's administration tools (ip, iptables) from the network fault tests.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace handpick::network_testing {

struct CommandResult {
  int exit_code = -1;  // 128 + signal when killed, -1 when it did not finish in time
  std::string output;  // its stdout (stderr goes to the test's log)
  bool ok() const { return exit_code == 0; }
};

// Absolute path of `tool` in the usual system directories, or "" when it is not installed.
std::string FindTool(const std::string& tool);

// Runs `tool` (found with FindTool) with `args` and waits up to `timeout` for it to finish.
// Throws std::runtime_error when the tool is not installed.
CommandResult RunTool(const std::string& tool, const std::vector<std::string>& args,
                      std::chrono::milliseconds timeout = std::chrono::seconds(10));

// RunTool, throwing std::runtime_error naming the command and its exit code on failure.
std::string RunToolOrThrow(const std::string& tool, const std::vector<std::string>& args);

// The argument list of `nsenter` that runs `program args` in the network namespace `ns` (made
// by `ip netns add`). nsenter joins the network namespace only; `ip netns exec` and `ip -n`
// also make a mount namespace, which fails in a chroot, where "/" is not a mount point.
std::vector<std::string> InNamespaceArgs(const std::string& ns, const std::string& program,
                                         const std::vector<std::string>& args);

// Runs `tool args` inside network namespace `ns`; throws on failure.
void RunInNamespaceOrThrow(const std::string& ns, const std::string& tool,
                           const std::vector<std::string>& args);

}  // namespace handpick::network_testing
