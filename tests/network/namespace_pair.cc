#include "tests/network/namespace_pair.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "tests/network/host_command.h"

namespace handpick::network_testing {
namespace {

constexpr int kMaxTestCases = 64;  // four addresses per /30 in one /24
const char* const kPrefix = "hp-";

bool ProcessExists(long pid) { return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

// 10.77.X.Y/30: X from the process id, Y from the test case; host 1 or 2 of the /30.
std::string AddressAt(int test_case, int host) {
  return "10.77." + std::to_string(getpid() % 250) + "." + std::to_string(test_case * 4 + host);
}

}  // namespace

std::string NamespaceSupportProblem() {
  if (geteuid() != 0) return "needs root (network namespaces and iptables); CI runs as root";
  if (FindTool("ip").empty()) return "the ip tool is not installed (deploy/install-deps.sh installs iproute2)";
  if (FindTool("iptables").empty()) return "iptables is not installed (deploy/install-deps.sh installs it)";
  if (FindTool("nsenter").empty()) return "nsenter is not installed (Debian's util-linux has it)";
  if (!RunTool("ip", {"netns", "list"}).ok()) return "`ip netns` is not available here";
  return "";
}

NamespacePair::NamespacePair(int test_case) {
  if (test_case < 0 || test_case >= kMaxTestCases) {
    throw std::invalid_argument("NamespacePair: test case must be 0..63");
  }
  const std::string tag = std::to_string(getpid()) + "-" + std::to_string(test_case);
  operator_ns_ = kPrefix + tag + "-op";
  robot_ns_ = kPrefix + tag + "-rb";
  // Interface names are limited to 15 characters.
  operator_interface_ = "hp" + tag + "o";
  robot_interface_ = "hp" + tag + "r";
  operator_address_ = AddressAt(test_case, 1);
  robot_address_ = AddressAt(test_case, 2);
  try {
    Create();
  } catch (...) {
    Remove();
    throw;
  }
}

NamespacePair::~NamespacePair() { Remove(); }

void NamespacePair::Create() {
  RunToolOrThrow("ip", {"netns", "add", operator_ns_});
  RunToolOrThrow("ip", {"netns", "add", robot_ns_});
  RunToolOrThrow("ip", {"link", "add", operator_interface_, "netns", operator_ns_, "type", "veth",
                        "peer", "name", robot_interface_, "netns", robot_ns_});
  const auto configure = [](const std::string& ns, const std::string& interface,
                            const std::string& address) {
    RunInNamespaceOrThrow(ns, "ip", {"link", "set", "lo", "up"});
    RunInNamespaceOrThrow(ns, "ip", {"addr", "add", address + "/30", "dev", interface});
    RunInNamespaceOrThrow(ns, "ip", {"link", "set", interface, "up"});
  };
  configure(operator_ns_, operator_interface_, operator_address_);
  configure(robot_ns_, robot_interface_, robot_address_);
}

void NamespacePair::Remove() noexcept {
  // Deleting a namespace deletes its veth end, and with it the peer; rules go with it too.
  for (const std::string& ns : {operator_ns_, robot_ns_}) {
    try {
      RunTool("ip", {"netns", "delete", ns});
    } catch (...) {
      // Nothing more can be done here; RemoveStale cleans up on the next run.
    }
  }
}

void NamespacePair::RemoveStale() {
  const CommandResult listed = RunTool("ip", {"netns", "list"});
  const std::regex ours(R"(^hp-([0-9]+)-[0-9]+-(op|rb)\b)");
  std::istringstream lines(listed.output);
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (!std::regex_search(line, match, ours)) continue;
    if (ProcessExists(std::stol(match[1].str()))) continue;
    const std::string name = line.substr(0, line.find(' '));
    RunTool("ip", {"netns", "delete", name});
  }
}

}  // namespace handpick::network_testing
