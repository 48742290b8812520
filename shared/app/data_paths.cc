#include "shared/app/data_paths.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace handpick::app {
namespace {

// True when `path` is `directory` or lies below it (both made absolute and normal).
bool IsInside(const std::filesystem::path& path, const std::filesystem::path& directory) {
  if (path.empty() || directory.empty()) return false;
  const auto p = path.lexically_normal();
  const auto d = directory.lexically_normal();
  const auto [d_end, p_end] = std::mismatch(d.begin(), d.end(), p.begin(), p.end());
  return d_end == d.end() || (std::next(d_end) == d.end() && d_end->empty());
}

void AddUnique(std::vector<std::filesystem::path>& list, const std::filesystem::path& dir) {
  if (dir.empty()) return;
  auto normal = dir.lexically_normal();
  if (!normal.has_filename() && normal.has_parent_path() && normal != normal.root_path()) {
    normal = normal.parent_path();  // "/a/b/" and "/a/b" are one directory
  }
  if (std::find(list.begin(), list.end(), normal) == list.end()) list.push_back(normal);
}

}  // namespace

DataSearchInputs DataSearchInputsOfThisProcess() {
  DataSearchInputs inputs;
  if (const char* env = std::getenv("HANDPICK_DATA_DIR")) inputs.data_dir_env = env;
  std::error_code error;
  inputs.executable = std::filesystem::read_symlink("/proc/self/exe", error);
  inputs.build_dir = HANDPICK_BUILD_DIR;
  inputs.source_data_dir = HANDPICK_SOURCE_DATA_DIR;
  inputs.install_data_dir = HANDPICK_INSTALL_DATA_DIR;
  return inputs;
}

std::vector<std::filesystem::path> DataDirectories(const DataSearchInputs& inputs) {
  std::vector<std::filesystem::path> dirs;
  AddUnique(dirs, inputs.data_dir_env);
  if (IsInside(inputs.executable, inputs.build_dir)) AddUnique(dirs, inputs.source_data_dir);
  if (!inputs.executable.empty()) {
    // <prefix>/bin/program -> <prefix>/share/handpick
    AddUnique(dirs, inputs.executable.parent_path().parent_path() / "share" / "handpick");
  }
  AddUnique(dirs, inputs.install_data_dir);
  return dirs;
}

std::optional<std::filesystem::path> FindDataFile(
    const std::filesystem::path& relative, const std::vector<std::filesystem::path>& directories) {
  for (const auto& dir : directories) {
    std::error_code error;
    const auto candidate = dir / relative;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
  }
  return std::nullopt;
}

std::filesystem::path RequireDataFile(const std::filesystem::path& relative) {
  const auto dirs = DataDirectories(DataSearchInputsOfThisProcess());
  if (auto found = FindDataFile(relative, dirs)) return *found;
  std::string searched;
  for (const auto& dir : dirs) searched += (searched.empty() ? "" : ", ") + dir.string();
  throw std::invalid_argument(fmt::format(
      "data file '{}' not found in {}; install handpick-common or set HANDPICK_DATA_DIR to the "
      "folder that holds dds/ and config/",
      relative.string(), searched));
}

}  // namespace handpick::app
