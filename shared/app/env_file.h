// `--env-file FILE`: a terminal run takes the settings the services take from
// /etc/default/handpick-* (systemd EnvironmentFile= syntax). The file's variables go into the
// environment before the command line is parsed, so the flags that read a HANDPICK_* variable
// (--domain: HANDPICK_DDS_DOMAIN, ...) default to them and the DDS profiles expand them
// (${HANDPICK_DDS_PEER}); a flag on the command line still wins.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace handpick::app {

// One VAR=value line of an environment file.
struct EnvSetting {
  std::string name;
  std::string value;
  std::string origin;  // "FILE:LINE"
};

// The assignments of `file`, in order. Blank lines and lines starting with '#' or ';' are
// skipped; a value may be in double or single quotes (as systemd reads it). Throws
// std::invalid_argument "FILE:LINE: what is wrong; what to do" for a line that is no
// assignment, a name that is no variable name or a quote left open, and "cannot read FILE"
// when it cannot be opened.
std::vector<EnvSetting> ReadEnvFile(const std::filesystem::path& file);

// Parses the text of an environment file; `file` names it in the origins and errors.
std::vector<EnvSetting> ParseEnvFile(std::string_view text, const std::string& file);

// The values of every `--env-file FILE` / `--env-file=FILE` in `args` (the arguments without
// the program name, up to a "--"), in order.
std::vector<std::string> EnvFileArguments(const std::vector<std::string>& args);

}  // namespace handpick::app
