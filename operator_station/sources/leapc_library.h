// The Ultraleap runtime library (libLeapC.so of SDK 5 or 6), opened at run time so every build
// of the station, the Debian package included, offers `--source leapc` and needs the library
// only where a controller is used. The test double is a shared library opened the same way.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "operator_station/sources/leapc_api.h"

namespace handpick::sources {

// Where the library is looked for when no path is configured: the dynamic loader's own search
// (LD_LIBRARY_PATH, ld.so.cache) for each name, then where Ultraleap's packages install it.
const std::vector<std::string>& LeapCLibraryCandidates();

// The library could not be opened or lacks a function: says what was tried and what to do.
class LeapCLibraryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LeapCLibrary {
 public:
  // Opens `path`, or the first of LeapCLibraryCandidates() that opens when `path` is empty,
  // and resolves every function of LeapCFunctions. Throws LeapCLibraryError.
  static std::shared_ptr<const LeapCLibrary> Open(const std::string& path);
  ~LeapCLibrary();
  LeapCLibrary(const LeapCLibrary&) = delete;
  LeapCLibrary& operator=(const LeapCLibrary&) = delete;

  const LeapCFunctions& api() const { return api_; }
  const std::string& path() const { return path_; }

 private:
  LeapCLibrary(void* handle, std::string path);

  void* handle_;
  std::string path_;
  LeapCFunctions api_{};
};

}  // namespace handpick::sources
