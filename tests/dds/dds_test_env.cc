#include "tests/dds/dds_test_env.h"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#include "tests/support/built_program.h"

namespace handpick::testing {
namespace {

std::string LoopbackProfile() {
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  if (source == nullptr) throw std::runtime_error("HANDPICK_SOURCE_DIR is not set; run via ctest");
  return std::string(source) + "/deploy/dds/loopback.xml";
}

void SetProcessTag() {
  const std::string tag = "handpick-test-" + std::to_string(getpid());
  setenv("HANDPICK_DDS_TAG", tag.c_str(), 0);  // keep a tag inherited from a parent test
}

}  // namespace

std::uint32_t TestDomain(int test_case) {
  // Domains 10..229: blocks of kTestCasesMax per process id.
  const auto block = static_cast<std::uint32_t>(getpid()) % 22;
  return 10 + block * kTestCasesMax + static_cast<std::uint32_t>(test_case % kTestCasesMax);
}

dds::DdsFlags LoopbackFlags(std::uint32_t domain) {
  SetProcessTag();
  dds::DdsFlags flags;
  flags.domain_id = domain;
  flags.profile = LoopbackProfile();
  return flags;
}

std::vector<std::string> LoopbackArgs(std::uint32_t domain) {
  const dds::DdsFlags flags = LoopbackFlags(domain);
  return {"--domain", std::to_string(flags.domain_id), "--dds-profile", flags.profile};
}

std::string TestPeerPath() { return handpick::testing::BuiltProgram(HANDPICK_DDS_TEST_PEER); }

}  // namespace handpick::testing
