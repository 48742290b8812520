// What every handpick program shares: the common flags and one boundary that turns errors
// into messages and documented exit codes.
#pragma once

#include <google/protobuf/message.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "shared/app/cli_fwd.h"

namespace handpick::app {

// Exit codes of every handpick program.
enum ExitCode : int {
  kExitOk = 0,           // success
  kExitFailure = 1,      // the work failed at run time (device lost, peer gone, ...)
  kExitUsage = 2,        // bad command line or invalid configuration
  kExitUnreachable = 3,  // handpick-kinematics: the target has no admissible solution
};

// Flags every program takes.
struct CommonFlags {
  std::string config_file;   // --config FILE; empty = built-in defaults
  // --env-file FILE, repeatable: VAR=value lines (as /etc/default/handpick-*) set in the
  // environment before the flags are read (shared/app/env_file.h).
  std::vector<std::string> env_files;
  bool print_config = false;  // --print-config: print the effective config and exit
  std::string log_level = "info";

  // The --config file for the config loaders; empty = the built-in defaults alone.
  std::optional<std::filesystem::path> config_path() const {
    if (config_file.empty()) return std::nullopt;
    return std::filesystem::path(config_file);
  }
};

// Adds --config, --env-file, --print-config, --log-level and --version to `app`.
void AddCommonFlags(CLI::App& app, CommonFlags& flags);

// Applies the --env-file files, parses the command line, applies --log-level, logs where each
// flag that reads a HANDPICK_* variable got its value, then runs `body`. CLI errors, a bad
// environment file, configuration errors and any exception escaping `body` become one clear
// message on stderr and an exit code.
int RunProgram(CLI::App& app, int argc, char** argv, CommonFlags& flags,
               const std::function<int()>& body);

// Prints `config` in text format on stdout (for --print-config) and returns kExitOk.
int PrintConfig(const google::protobuf::Message& config);

// The project's version string, e.g. "0.1.0".
const char* Version();

}  // namespace handpick::app
