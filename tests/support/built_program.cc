#include "tests/support/built_program.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace handpick::testing {
namespace {

std::filesystem::path BuildRoot() {
  if (const char* env = std::getenv("HANDPICK_BINARY_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  for (auto dir = self.parent_path(); !error && !dir.empty(); dir = dir.parent_path()) {
    if (std::filesystem::exists(dir / "CMakeCache.txt", error)) return dir;
    if (dir == dir.root_path()) break;
  }
  throw std::runtime_error("cannot find the build tree of " + self.string() +
                           ": run the test through ctest or set HANDPICK_BINARY_DIR");
}

}  // namespace

std::string BuiltProgram(const std::string& path_in_build_tree) {
  static const std::filesystem::path root = BuildRoot();
  return (root / path_in_build_tree).string();
}

}  // namespace handpick::testing
