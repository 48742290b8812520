// Isolation for tests over real DDS: a domain id per test case derived from the process id
// and a domain tag unique to this process, so parallel ctest runs never see each other.
#pragma once

#include <string>
#include <vector>

#include "shared/dds/dds_flags.h"

namespace handpick::testing {

// Domain id for the test case numbered `test_case` (0..kTestCasesMax-1) of this process.
std::uint32_t TestDomain(int test_case);
inline constexpr int kTestCasesMax = 10;

// DDS flags for the loopback profile on `domain` (and sets HANDPICK_DDS_TAG for this process
// and its children).
dds::DdsFlags LoopbackFlags(std::uint32_t domain);

// The same flags as command-line arguments for a child program.
std::vector<std::string> LoopbackArgs(std::uint32_t domain);

// Path of a built test program (from the compile definition HANDPICK_DDS_TEST_PEER).
std::string TestPeerPath();

}  // namespace handpick::testing
