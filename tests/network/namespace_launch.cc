#include "tests/network/namespace_launch.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "tests/network/host_command.h"

namespace handpick::network_testing {

std::vector<std::string> WifiDdsArgs(std::uint32_t domain, const std::string& peer) {
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  if (source == nullptr) throw std::runtime_error("HANDPICK_SOURCE_DIR is not set; run via ctest");
  return {"--domain",      std::to_string(domain),
          "--dds-profile", std::string(source) + "/deploy/dds/wifi-unicast.xml",
          "--dds-peer",    peer};
}

std::vector<std::string> HostProgramArgs(const std::string& robot_id,
                                         const std::vector<std::string>& extra,
                                         std::uint32_t domain, const std::string& peer) {
  std::vector<std::string> args = {"--robot-id", robot_id, "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  const std::vector<std::string> dds = WifiDdsArgs(domain, peer);
  args.insert(args.end(), dds.begin(), dds.end());
  return args;
}

std::unique_ptr<ChildProcess> StartInNamespace(const std::string& ns, const std::string& program,
                                               const std::vector<std::string>& args) {
  return std::make_unique<ChildProcess>(FindTool("nsenter"), InNamespaceArgs(ns, program, args));
}

std::string FaketimeLibrary() {
  for (const char* path : {"/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1",
                           "/usr/lib/aarch64-linux-gnu/faketime/libfaketimeMT.so.1"}) {
    if (std::filesystem::exists(path)) return path;
  }
  return "";
}

std::unique_ptr<ChildProcess> StartWithShiftedClocks(const std::string& ns,
                                                     const std::string& offset_file,
                                                     ShiftedClocks clocks,
                                                     const std::string& program,
                                                     const std::vector<std::string>& args) {
  const std::string library = FaketimeLibrary();
  if (library.empty()) throw std::runtime_error("libfaketime is missing: apt-get install faketime");
  std::vector<std::string> shifted = {"LD_PRELOAD=" + library,
                                      "FAKETIME_TIMESTAMP_FILE=" + offset_file,
                                      "FAKETIME_CACHE_DURATION=1"};
  if (clocks == ShiftedClocks::kWallOnly) {
    shifted.push_back("FAKETIME_DONT_FAKE_MONOTONIC=1");
    shifted.push_back("DONT_FAKE_MONOTONIC=1");  // the same, for libfaketime before 0.9.8
  }
  shifted.push_back(program);
  shifted.insert(shifted.end(), args.begin(), args.end());
  return StartInNamespace(ns, FindTool("env"), shifted);
}

}  // namespace handpick::network_testing
