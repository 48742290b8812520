#include "tests/network/link_impairment.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tests/network/host_command.h"
#include "tests/support/built_program.h"

namespace handpick::network_testing {
namespace {

using namespace std::chrono_literals;

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", value);
  return text;
}

// The iptables direction flag for `chain`: packets coming in, or going out of, the interface.
std::string InterfaceFlag(const std::string& chain) { return chain == "INPUT" ? "-i" : "-o"; }

std::vector<std::string> Split(const std::string& text) {
  std::istringstream words(text);
  std::vector<std::string> parts;
  for (std::string word; words >> word;) parts.push_back(word);
  return parts;
}

std::string RandomLossMatch(double probability) {
  return "-m statistic --mode random --probability " + Number(probability) + " -j DROP";
}

}  // namespace

std::string NetemDelayProgram() {
  return handpick::testing::BuiltProgram(HANDPICK_NETEM_DELAY_PROGRAM);
}

LinkImpairment::LinkImpairment(std::string ns, std::string interface)
    : ns_(std::move(ns)), interface_(std::move(interface)) {}

void LinkImpairment::Rule(const std::string& action, const std::string& chain,
                          const std::string& match) {
  std::vector<std::string> args = {"-w", "5", action, chain};
  if (action == "-I") args.push_back("1");
  args.push_back(InterfaceFlag(chain));
  args.push_back(interface_);
  const std::vector<std::string> rest = Split(match);
  args.insert(args.end(), rest.begin(), rest.end());
  RunInNamespaceOrThrow(ns_, "iptables", args);
}

void LinkImpairment::AddRandomLoss(double probability) {
  if (probability <= 0 || probability >= 1) throw std::invalid_argument("loss must be in (0, 1)");
  for (const char* chain : {"INPUT", "OUTPUT"}) Rule("-A", chain, RandomLossMatch(probability));
}

void LinkImpairment::RemoveRandomLoss(double probability) {
  for (const char* chain : {"INPUT", "OUTPUT"}) Rule("-D", chain, RandomLossMatch(probability));
}

std::unique_ptr<handpick::testing::ChildProcess> LinkImpairment::AddDelay(std::uint16_t queue,
                                                                          const DelaySpec& delay,
                                                                          double seconds) {
  // Bind first, so the rules never queue packets that nobody takes (--queue-bypass would
  // pass them undelayed anyway).
  auto tool = std::make_unique<handpick::testing::ChildProcess>(
      FindTool("nsenter"),
      InNamespaceArgs(ns_, NetemDelayProgram(),
                      {"--queue", std::to_string(queue), "--delay-ms", Number(delay.mean_ms),
                       "--jitter-ms", Number(delay.jitter_ms), "--seed", std::to_string(delay.seed),
                       "--ramp-ms-per-s", Number(delay.ramp_ms_per_s), "--drain-ms",
                       Number(delay.drain_ms), "--seconds", Number(seconds), "--realtime"}));
  const std::optional<std::string> ready = tool->ReadLine(10s);
  if (!ready || ready->rfind("ready", 0) != 0) {
    throw std::runtime_error("handpick-netem-delay did not bind NFQUEUE " + std::to_string(queue) +
                             " in " + ns_ + " (see its message above)");
  }
  for (const char* chain : {"INPUT", "OUTPUT"}) {
    Rule("-A", chain, "-j NFQUEUE --queue-num " + std::to_string(queue) + " --queue-bypass");
  }
  return tool;
}

void LinkImpairment::Cut() {
  if (cut_) return;
  for (const char* chain : {"INPUT", "OUTPUT"}) Rule("-I", chain, "-j DROP");
  cut_ = true;
}

void LinkImpairment::Restore() {
  if (!cut_) return;
  for (const char* chain : {"INPUT", "OUTPUT"}) Rule("-D", chain, "-j DROP");
  cut_ = false;
}

std::uint64_t LinkImpairment::RandomlyDropped() const {
  const CommandResult listed = RunTool(
      "nsenter", InNamespaceArgs(ns_, FindTool("iptables"), {"-w", "5", "-L", "-v", "-x", "-n"}));
  std::uint64_t dropped = 0;
  std::istringstream lines(listed.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("statistic") == std::string::npos) continue;
    const std::vector<std::string> columns = Split(line);
    if (!columns.empty()) dropped += std::stoull(columns[0]);
  }
  return dropped;
}

}  // namespace handpick::network_testing
