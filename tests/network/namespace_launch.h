// Starting handpick programs inside a network namespace with the Wi-Fi unicast DDS profile,
// the network fault tests' launcher.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/dds/child_process.h"

namespace handpick::network_testing {

using handpick::testing::ChildProcess;

// --domain, the Wi-Fi unicast profile (deploy/dds/wifi-unicast.xml) and --dds-peer `peer`.
std::vector<std::string> WifiDdsArgs(std::uint32_t domain, const std::string& peer);

// `program args` run in namespace `ns` (ip netns exec, which execs: the pid is the program's).
std::unique_ptr<ChildProcess> StartInNamespace(const std::string& ns, const std::string& program,
                                               const std::vector<std::string>& args);

}  // namespace handpick::network_testing
