#include "shared/app/env_file.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace handpick::app {
namespace {

constexpr std::string_view kSpaces = " \t\r";

std::string_view Trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(kSpaces);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kSpaces) - first + 1);
}

bool IsVariableName(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

[[noreturn]] void Refuse(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

// The value as systemd reads it: quotes around the whole value removed; inside double quotes
// a backslash escapes the next character.
std::string Unquoted(std::string_view value, const std::string& where) {
  if (value.empty() || (value.front() != '"' && value.front() != '\'')) {
    if (!value.empty() && value.back() == '\\') {
      Refuse(where,
             "a value continued on the next line ('\\' at the end) is not supported; "
             "put the whole value on one line");
    }
    return std::string(value);
  }
  const char quote = value.front();
  std::string text;
  for (std::size_t i = 1; i < value.size(); ++i) {
    const char c = value[i];
    if (c == quote) {
      if (!Trimmed(value.substr(i + 1)).empty()) {
        Refuse(where, "text after the closing quote; quote the whole value or nothing");
      }
      return text;
    }
    if (quote == '"' && c == '\\' && i + 1 < value.size()) {
      text += value[++i];
      continue;
    }
    text += c;
  }
  Refuse(where, std::string("the value's opening ") + quote +
                    " is never closed; close it on "
                    "the same line");
}

}  // namespace

std::vector<EnvSetting> ParseEnvFile(std::string_view text, const std::string& file) {
  std::vector<EnvSetting> settings;
  std::istringstream lines{std::string(text)};
  std::string raw;
  for (int number = 1; std::getline(lines, raw); ++number) {
    const std::string_view line = Trimmed(raw);
    if (line.empty() || line.front() == '#' || line.front() == ';') continue;
    const std::string where = file + ":" + std::to_string(number);
    const auto equals = line.find('=');
    if (equals == std::string_view::npos) {
      Refuse(where, "'" + std::string(line) +
                        "' is not an assignment; write NAME=value (e.g. HANDPICK_DDS_DOMAIN=5) "
                        "or start the line with # to make it a comment");
    }
    const std::string_view name = Trimmed(line.substr(0, equals));
    if (!IsVariableName(name)) {
      Refuse(where, "'" + std::string(name) +
                        "' is not a variable name: letters, digits and _, not starting with a "
                        "digit (the file is read as systemd reads it: no 'export')");
    }
    settings.push_back({.name = std::string(name),
                        .value = Unquoted(Trimmed(line.substr(equals + 1)), where),
                        .origin = where});
  }
  return settings;
}

std::vector<EnvSetting> ReadEnvFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw std::invalid_argument("--env-file " + file.string() +
                                ": cannot read it (does it exist, and may this user read it?)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseEnvFile(text.str(), file.string());
}

std::vector<std::string> EnvFileArguments(const std::vector<std::string>& args) {
  constexpr std::string_view kFlag = "--env-file";
  std::vector<std::string> files;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& token = args[i];
    if (token == "--") break;
    if (token == kFlag && i + 1 < args.size()) {
      files.push_back(args[++i]);
    } else if (token.rfind(std::string(kFlag) + "=", 0) == 0) {
      files.push_back(token.substr(kFlag.size() + 1));
    }
  }
  return files;
}

}  // namespace handpick::app
