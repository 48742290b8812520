// Where a program built by this tree is, from its path relative to the build root (the compile
// definitions made by handpick_built_program_paths). Relative, so that two clones compile the
// tests to the same objects and share the compile cache.
#pragma once

#include <string>

namespace handpick::testing {

// The build root is $HANDPICK_BINARY_DIR (ctest sets it) or else the nearest folder above this
// test program that holds CMakeCache.txt. Throws std::runtime_error when neither is found.
std::string BuiltProgram(const std::string& path_in_build_tree);

}  // namespace handpick::testing
