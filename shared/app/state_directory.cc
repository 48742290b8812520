#include "shared/app/state_directory.h"

#include <cstdlib>
#include <string>

namespace handpick::app {
namespace {

std::filesystem::path FromEnv(const char* name, const char* suffix) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return {};
  return std::filesystem::path(value) / suffix;
}

}  // namespace

std::filesystem::path DefaultStateDirectory() {
  // systemd's StateDirectory= may list several, separated by ':'; the first is ours.
  if (const char* systemd = std::getenv("STATE_DIRECTORY"); systemd != nullptr && *systemd) {
    const std::string dirs(systemd);
    return dirs.substr(0, dirs.find(':'));
  }
  if (auto dir = FromEnv("XDG_STATE_HOME", "handpick"); !dir.empty()) return dir;
  if (auto dir = FromEnv("HOME", ".local/state/handpick"); !dir.empty()) return dir;
  return "/tmp/handpick-state";
}

}  // namespace handpick::app
