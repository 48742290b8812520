#include "tests/network/host_command.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "tests/support/child_process.h"

namespace handpick::network_testing {
namespace {

std::string Joined(const std::string& tool, const std::vector<std::string>& args) {
  std::string text = tool;
  for (const std::string& arg : args) text += " " + arg;
  return text;
}

}  // namespace

std::string FindTool(const std::string& tool) {
  for (const char* dir : {"/usr/sbin", "/sbin", "/usr/bin", "/bin", "/usr/local/sbin"}) {
    const std::filesystem::path path = std::filesystem::path(dir) / tool;
    if (std::filesystem::exists(path)) return path.string();
  }
  return "";
}

CommandResult RunTool(const std::string& tool, const std::vector<std::string>& args,
                      std::chrono::milliseconds timeout) {
  const std::string path = FindTool(tool);
  if (path.empty())
    throw std::runtime_error(tool + " is not installed (see deploy/install-deps.sh)");
  handpick::testing::ChildProcess child(path, args);
  child.CloseStdin();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Reading to EOF first keeps a chatty tool from blocking on a full pipe.
  while (std::chrono::steady_clock::now() < deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (!child.ReadLine(left)) break;
  }
  CommandResult result;
  result.exit_code = child.WaitForExit(std::chrono::seconds(1)).value_or(-1);
  result.output = child.output();
  return result;
}

std::string RunToolOrThrow(const std::string& tool, const std::vector<std::string>& args) {
  const CommandResult result = RunTool(tool, args);
  if (!result.ok()) {
    throw std::runtime_error("'" + Joined(tool, args) + "' failed with exit code " +
                             std::to_string(result.exit_code) + " (see its message above)");
  }
  return result.output;
}

std::vector<std::string> InNamespaceArgs(const std::string& ns, const std::string& program,
                                         const std::vector<std::string>& args) {
  std::vector<std::string> full = {"--net=/run/netns/" + ns, "--", program};
  full.insert(full.end(), args.begin(), args.end());
  return full;
}

void RunInNamespaceOrThrow(const std::string& ns, const std::string& tool,
                           const std::vector<std::string>& args) {
  const std::string path = FindTool(tool);
  if (path.empty())
    throw std::runtime_error(tool + " is not installed (see deploy/install-deps.sh)");
  RunToolOrThrow("nsenter", InNamespaceArgs(ns, path, args));
}

}  // namespace handpick::network_testing
