// Support for the DDS Security tests: identities made by deploy/security/make-identities.sh in
// a temporary directory (ours, a foreign CA's, a tampered copy), the command-line flags that
// select them, and a loopback packet capture of one test domain's DDS ports.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "shared/dds/dds_flags.h"
#include "tests/support/child_process.h"

namespace handpick::security_testing {

// "" when `tool` is on PATH, otherwise why a test must skip.
std::string MissingTool(const std::string& tool);

// Sets of security files made once per test process (throws std::runtime_error on failure).
struct SecurityMaterial {
  std::filesystem::path ours;      // the deployment's CA, identities, governance, permissions
  std::filesystem::path foreign;   // the same made by a different CA
  std::filesystem::path tampered;  // ours with governance.p7s edited after signing
  // Our public files (CA certificates, governance) with the foreign CA's operator identity.
  std::filesystem::path impostor;
};
const SecurityMaterial& Material();

// Runs make-identities.sh with `args`; its exit code.
int RunMakeIdentities(const std::vector<std::string>& args);

// --dds-security DIR --dds-identity NAME.
std::vector<std::string> SecurityArgs(const std::filesystem::path& dir,
                                      const std::string& identity);
// Loopback test flags on `domain` plus the security files of `identity` in `dir`.
dds::DdsFlags SecureFlags(std::uint32_t domain, const std::filesystem::path& dir,
                          const std::string& identity);

// The UDP ports Cyclone's default mapping gives `domain` (7400 + 250 * domain, 250 ports).
std::pair<int, int> DomainPortRange(std::uint32_t domain);

// tcpdump on lo, writing every UDP datagram of `domain`'s ports to a pcap file.
class LoopbackCapture {
 public:
  // Starts tcpdump and waits until it captures; throws std::runtime_error if it does not.
  LoopbackCapture(std::uint32_t domain, const std::filesystem::path& pcap);
  // Stops tcpdump; the captured file's bytes.
  std::string Finish();

 private:
  std::filesystem::path pcap_;
  std::unique_ptr<handpick::testing::ChildProcess> tcpdump_;
};

// Occurrences of `needle` in `haystack`.
std::size_t CountOccurrences(const std::string& haystack, const std::string& needle);
// Occurrences of `needle` in `haystack` that are not the text of an XML element `element`
// (`<element>needle</element>`). An occurrence counts as the element's text when either tag is
// intact beside it: a large sample is sent in fragments of about 1.4 KB, and a fragment's
// headers may cut one of the two tags, never both.
std::size_t CountOutsideElement(const std::string& haystack, const std::string& needle,
                                const std::string& element);

// Path of the security_intruder test program.
std::string IntruderProgram();

}  // namespace handpick::security_testing
