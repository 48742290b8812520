// Starting handpick programs inside a network namespace with the Wi-Fi unicast DDS profile,
// the network fault tests' launcher.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/support/child_process.h"

namespace handpick::network_testing {

using handpick::testing::ChildProcess;

// --domain, the Wi-Fi unicast profile (deploy/dds/wifi-unicast.xml) and --dds-peer `peer`.
std::vector<std::string> WifiDdsArgs(std::uint32_t domain, const std::string& peer);

// The arguments of a handpick program on one of the two hosts: --robot-id, warnings only,
// `extra`, then WifiDdsArgs.
std::vector<std::string> HostProgramArgs(const std::string& robot_id,
                                         const std::vector<std::string>& extra,
                                         std::uint32_t domain, const std::string& peer);

// `program args` run in namespace `ns` (ip netns exec, which execs: the pid is the program's).
std::unique_ptr<ChildProcess> StartInNamespace(const std::string& ns, const std::string& program,
                                               const std::vector<std::string>& args);

// Debian's libfaketime (package faketime) for threaded programs, or "" when it is missing.
std::string FaketimeLibrary();

// Clocks of its own for a program, as on another machine: libfaketime shifts CLOCK_REALTIME
// by the offset written in `offset_file` ("-10m", "+0", "-30s"; re-read every second, so
// rewriting the file steps the clock like an NTP step). CLOCK_MONOTONIC stays true unless
// `monotonic_too` (another boot: the same constant offset). The same program, args and
// namespace as StartInNamespace.
enum class ShiftedClocks { kWallOnly, kWallAndMonotonic };
std::unique_ptr<ChildProcess> StartWithShiftedClocks(const std::string& ns,
                                                     const std::string& offset_file,
                                                     ShiftedClocks clocks,
                                                     const std::string& program,
                                                     const std::vector<std::string>& args);

}  // namespace handpick::network_testing
