#include "tests/network/namespace_launch.h"

#include <cstdlib>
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

std::unique_ptr<ChildProcess> StartInNamespace(const std::string& ns, const std::string& program,
                                               const std::vector<std::string>& args) {
  return std::make_unique<ChildProcess>(FindTool("nsenter"), InNamespaceArgs(ns, program, args));
}

}  // namespace handpick::network_testing
