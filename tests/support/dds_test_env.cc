#include "tests/support/dds_test_env.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "tests/support/built_program.h"

namespace handpick::testing {
namespace {

// deploy/dds/loopback.xml, or the profile a bench names in HANDPICK_TEST_DDS_PROFILE (e.g.
// wifi-unicast: the programs then use the Wi-Fi profile on this one machine).
std::string TestProfile() {
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  if (source == nullptr) throw std::runtime_error("HANDPICK_SOURCE_DIR is not set; run via ctest");
  const char* name = std::getenv("HANDPICK_TEST_DDS_PROFILE");
  const std::string profile = std::string(source) + "/deploy/dds/" +
                              (name != nullptr && *name != '\0' ? name : "loopback") + ".xml";
  if (!std::filesystem::exists(profile)) {
    throw std::runtime_error("DDS profile " + profile +
                             " does not exist; HANDPICK_TEST_DDS_PROFILE names a file of "
                             "deploy/dds without .xml");
  }
  return profile;
}

void SetProcessTag() {
  const std::string tag = "handpick-test-" + std::to_string(getpid());
  setenv("HANDPICK_DDS_TAG", tag.c_str(), 0);  // keep a tag inherited from a parent test
}

constexpr std::uint32_t kDomainBlocks = 22;

// This process's block of test domains, held with a lock file for its lifetime so that test
// processes running side by side (ctest -j) never share a domain: the block of pid % 22 alone
// collided now and then, and a capture of one domain's ports then saw another test's plain
// traffic. Starts at the pid's block; falls back to it if every block is taken.
std::uint32_t ProcessDomainBlock() {
  static const std::uint32_t block = [] {
    const auto first = static_cast<std::uint32_t>(getpid()) % kDomainBlocks;
    std::error_code ignored;
    const auto dir = std::filesystem::temp_directory_path(ignored) / "handpick-test-domains";
    std::filesystem::create_directories(dir, ignored);
    for (std::uint32_t k = 0; k < kDomainBlocks; ++k) {
      const std::uint32_t candidate = (first + k) % kDomainBlocks;
      const std::string path = (dir / ("block-" + std::to_string(candidate))).string();
      const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) break;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return candidate;  // fd stays open: the lock
      ::close(fd);
    }
    return first;
  }();
  return block;
}

}  // namespace

std::uint32_t TestDomain(int test_case) {
  // Domains 10..229: a block of kTestCasesMax per test process.
  return 10 + ProcessDomainBlock() * kTestCasesMax +
         static_cast<std::uint32_t>(test_case % kTestCasesMax);
}

dds::DdsFlags LoopbackFlags(std::uint32_t domain) {
  SetProcessTag();
  dds::DdsFlags flags;
  flags.domain_id = domain;
  flags.profile = TestProfile();
  return flags;
}

std::vector<std::string> LoopbackArgs(std::uint32_t domain) {
  const dds::DdsFlags flags = LoopbackFlags(domain);
  return {"--domain", std::to_string(flags.domain_id), "--dds-profile", flags.profile};
}

std::string TestPeerPath() { return handpick::testing::BuiltProgram(HANDPICK_DDS_TEST_PEER); }

}  // namespace handpick::testing
