// Whether the Node.js checkers of tests/js can run: node on the PATH and the npm packages that
// deploy/js-deps.sh installs. Tests that drive them skip with the returned reason otherwise, so
// a machine whose npm registry is unreachable still runs everything else.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace handpick::testing {

inline std::optional<std::string> JsChecksUnavailable(const std::string& package) {
  if (std::system("node --version > /dev/null 2>&1") != 0) {
    return "node is not on the PATH (deploy/install-deps.sh installs nodejs)";
  }
  const char* source_dir = std::getenv("HANDPICK_SOURCE_DIR");
  const std::filesystem::path modules =
      std::filesystem::path(source_dir ? source_dir : ".") / "tests/js/node_modules";
  if (!std::filesystem::exists(modules / package / "package.json")) {
    return "the npm package " + package + " is not in " + modules.string() +
           " (run deploy/js-deps.sh; it needs the npm registry)";
  }
  return std::nullopt;
}

}  // namespace handpick::testing
