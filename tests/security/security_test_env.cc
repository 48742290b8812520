#include "tests/security/security_test_env.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/support/dds_test_env.h"
#include "tests/support/built_program.h"

namespace handpick::security_testing {
namespace {

using namespace std::chrono_literals;

std::filesystem::path SourceDir() {
  const char* source = std::getenv("HANDPICK_SOURCE_DIR");
  if (source == nullptr) throw std::runtime_error("HANDPICK_SOURCE_DIR is not set; run via ctest");
  return source;
}

std::string Quoted(const std::string& text) { return "'" + text + "'"; }

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Changes one domain bound inside the signed text of governance.p7s, keeping its signature.
void TamperGovernance(const std::filesystem::path& governance) {
  std::string text = ReadFile(governance);
  const std::string from = "<max>230</max>";
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("governance has no <max>230</max>");
  text.replace(at, from.size(), "<max>229</max>");
  std::ofstream(governance, std::ios::binary | std::ios::trunc) << text;
}

SecurityMaterial MakeMaterial() {
  const auto root = std::filesystem::temp_directory_path() /
                    ("handpick-security-test-" + std::to_string(getpid()));
  std::filesystem::remove_all(root);
  // The private keys made here must not outlive the test process.
  static const std::filesystem::path cleanup_root = root;
  std::atexit([] { std::filesystem::remove_all(cleanup_root); });
  SecurityMaterial material{root / "ours", root / "foreign", root / "tampered", root / "impostor"};
  for (const auto& dir : {material.ours, material.foreign}) {
    if (RunMakeIdentities({"--out", dir.string()}) != 0) {
      throw std::runtime_error("make-identities.sh failed for " + dir.string());
    }
  }
  std::filesystem::copy(material.ours, material.tampered, std::filesystem::copy_options::recursive);
  TamperGovernance(material.tampered / "governance.p7s");
  std::filesystem::create_directories(material.impostor / "operator");
  for (const char* name : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s"}) {
    std::filesystem::copy_file(material.ours / name, material.impostor / name);
  }
  for (const char* name : {"cert.pem", "key.pem", "permissions.p7s"}) {
    std::filesystem::copy_file(material.foreign / "operator" / name,
                               material.impostor / "operator" / name);
  }
  return material;
}

}  // namespace

std::string MissingTool(const std::string& tool) {
  const std::string probe = "command -v " + tool + " >/dev/null 2>&1";
  if (std::system(probe.c_str()) == 0) return {};
  return tool + " is not installed (deploy/install-deps.sh installs it)";
}

const SecurityMaterial& Material() {
  static const SecurityMaterial material = MakeMaterial();
  return material;
}

int RunMakeIdentities(const std::vector<std::string>& args) {
  std::string command = Quoted((SourceDir() / "deploy/security/make-identities.sh").string());
  for (const std::string& arg : args) command += " " + Quoted(arg);
  command += " >/dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> SecurityArgs(const std::filesystem::path& dir,
                                      const std::string& identity) {
  return {"--dds-security", dir.string(), "--dds-identity", identity};
}

dds::DdsFlags SecureFlags(std::uint32_t domain, const std::filesystem::path& dir,
                          const std::string& identity) {
  dds::DdsFlags flags = handpick::testing::LoopbackFlags(domain);
  flags.security_dir = dir.string();
  flags.identity = identity;
  return flags;
}

std::pair<int, int> DomainPortRange(std::uint32_t domain) {
  const int base = 7400 + 250 * static_cast<int>(domain);
  return {base, base + 249};
}

LoopbackCapture::LoopbackCapture(std::uint32_t domain, const std::filesystem::path& pcap)
    : pcap_(pcap) {
  std::filesystem::remove(pcap_);
  const auto [low, high] = DomainPortRange(domain);
  tcpdump_ = std::make_unique<handpick::testing::ChildProcess>(
      "/usr/bin/env", std::vector<std::string>{"tcpdump", "-i", "lo", "-U", "-Z", "root", "-s", "0",
                                               "-w", pcap_.string(), "udp", "portrange",
                                               std::to_string(low) + "-" + std::to_string(high)});
  // tcpdump writes the pcap header once it is capturing.
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!(std::filesystem::exists(pcap_) && std::filesystem::file_size(pcap_) >= 24)) {
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error("tcpdump did not start capturing on lo (needs root)");
    }
    std::this_thread::sleep_for(20ms);
  }
}

std::string LoopbackCapture::Finish() {
  tcpdump_->Signal(SIGINT);
  tcpdump_->WaitForExit(10s);
  return ReadFile(pcap_);
}

std::size_t CountOccurrences(const std::string& haystack, const std::string& needle) {
  std::size_t count = 0;
  for (auto at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + 1)) {
    ++count;
  }
  return count;
}

std::size_t CountOutsideElement(const std::string& haystack, const std::string& needle,
                                const std::string& element) {
  const std::string open = "<" + element + ">";
  const std::string close = "</" + element + ">";
  std::size_t outside = 0;
  for (auto at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + 1)) {
    const bool opened =
        at >= open.size() && haystack.compare(at - open.size(), open.size(), open) == 0;
    const bool closed = haystack.compare(at + needle.size(), close.size(), close) == 0;
    if (!opened && !closed) ++outside;
  }
  return outside;
}

std::string IntruderProgram() {
  return handpick::testing::BuiltProgram(HANDPICK_SECURITY_INTRUDER_PROGRAM);
}

}  // namespace handpick::security_testing
