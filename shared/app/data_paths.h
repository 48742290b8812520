// Where a handpick program finds the project's data files (Cyclone DDS profiles, reference
// configs) both when run from a build directory and when installed from the Debian packages.
// The layout is the same everywhere: dds/lan.xml, config/robot.default.pbtxt, ...
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace handpick::app {

// What the search depends on; DataSearchInputsOfThisProcess() fills it in.
struct DataSearchInputs {
  std::string data_dir_env;                // $HANDPICK_DATA_DIR, "" when unset
  std::filesystem::path executable;        // this program's file (/proc/self/exe)
  std::filesystem::path build_dir;         // the build directory this program was built in
  std::filesystem::path source_data_dir;   // <source tree>/deploy
  std::filesystem::path install_data_dir;  // CMAKE_INSTALL_FULL_DATADIR/handpick
};

// The inputs for the running program (compile-time paths, environment, /proc/self/exe).
DataSearchInputs DataSearchInputsOfThisProcess();

// The data directories in search order: $HANDPICK_DATA_DIR; the source tree's deploy/ when the
// executable lies inside its build directory; <executable>/../../share/handpick (a relocated
// install); the compile-time install directory. Duplicates removed. Pure.
std::vector<std::filesystem::path> DataDirectories(const DataSearchInputs& inputs);

// The first existing `relative` (e.g. "dds/lan.xml") in `directories`, or nullopt.
std::optional<std::filesystem::path> FindDataFile(
    const std::filesystem::path& relative, const std::vector<std::filesystem::path>& directories);

// FindDataFile over this process's directories; throws std::invalid_argument naming every
// directory searched and HANDPICK_DATA_DIR when `relative` is nowhere (start-up only).
std::filesystem::path RequireDataFile(const std::filesystem::path& relative);

}  // namespace handpick::app
