#include "operator_station/sources/leapc_library.h"

#include <dlfcn.h>

namespace handpick::sources {
namespace {

constexpr const char* kInstallHint =
    "install Ultraleap Hand Tracking (the ultraleap-hand-tracking-service package of Gemini 5 "
    "or later, from Ultraleap's developer site) or set hand.source.leapc_library to the path "
    "of its libLeapC.so";

template <class Function>
void Resolve(void* handle, const char* name, const std::string& path, Function* out) {
  dlerror();
  void* symbol = dlsym(handle, name);
  if (symbol == nullptr) {
    const char* why = dlerror();
    throw LeapCLibraryError(path + " has no " + name + " (" + (why ? why : "not found") +
                            "): it is not a LeapC library of SDK 5 or 6; " + kInstallHint);
  }
  *out = reinterpret_cast<Function>(symbol);
}

}  // namespace

const std::vector<std::string>& LeapCLibraryCandidates() {
  static const std::vector<std::string> candidates = {
      "libLeapC.so.6",
      "libLeapC.so.5",
      "libLeapC.so",
      "/usr/lib/ultraleap-hand-tracking-service/libLeapC.so.6",
      "/usr/lib/ultraleap-hand-tracking-service/libLeapC.so.5",
      "/usr/lib/ultraleap-hand-tracking-service/libLeapC.so",
      "/usr/share/doc/ultraleap-hand-tracking-service/lib/libLeapC.so",
      "/opt/ultraleap/LeapSDK/lib/libLeapC.so",
  };
  return candidates;
}

std::shared_ptr<const LeapCLibrary> LeapCLibrary::Open(const std::string& path) {
  const std::vector<std::string> tried =
      path.empty() ? LeapCLibraryCandidates() : std::vector<std::string>{path};
  std::string failures;
  for (const std::string& candidate : tried) {
    // RTLD_LOCAL: LeapC's own dependencies stay out of the station's symbol space.
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle != nullptr) {
      return std::shared_ptr<const LeapCLibrary>(new LeapCLibrary(handle, candidate));
    }
    const char* why = dlerror();  // names the file already
    failures += "\n  " + (why ? std::string(why) : candidate + ": cannot be opened");
  }
  throw LeapCLibraryError("the Ultraleap LeapC library could not be opened (tried:" + failures +
                          ");\n" + kInstallHint);
}

LeapCLibrary::LeapCLibrary(void* handle, std::string path)
    : handle_(handle), path_(std::move(path)) {
  try {
    Resolve(handle_, "LeapCreateConnection", path_, &api_.create_connection);
    Resolve(handle_, "LeapOpenConnection", path_, &api_.open_connection);
    Resolve(handle_, "LeapPollConnection", path_, &api_.poll_connection);
    Resolve(handle_, "LeapCloseConnection", path_, &api_.close_connection);
    Resolve(handle_, "LeapDestroyConnection", path_, &api_.destroy_connection);
  } catch (...) {
    dlclose(handle_);
    throw;
  }
}

LeapCLibrary::~LeapCLibrary() { dlclose(handle_); }

}  // namespace handpick::sources
