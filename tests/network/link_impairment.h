// Impairs one host's side of the veth link with iptables inside its namespace: random loss
// (-m statistic), a delay through handpick-netem-delay (-j NFQUEUE), and a full cut. Rules
// match only the veth interface, so traffic among the host's own processes is untouched.
// The namespace's removal removes the rules; Restore() lifts a cut early.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "tests/support/child_process.h"
#include "tests/network/held_packet_queue.h"

namespace handpick::network_testing {

class LinkImpairment {
 public:
  LinkImpairment(std::string ns, std::string interface);

  // Drops each packet in and out of the interface with `probability` (0..1).
  void AddRandomLoss(double probability);
  // Removes the rules AddRandomLoss(probability) added (the link stops losing packets).
  void RemoveRandomLoss(double probability);
  // Sends the interface's packets (both directions) through NFQUEUE `queue` and starts
  // handpick-netem-delay on it for at most `seconds`; waits until the tool is bound.
  // The returned process ends by itself; destroying it stops it earlier.
  std::unique_ptr<handpick::testing::ChildProcess> AddDelay(std::uint16_t queue,
                                                            const DelaySpec& delay, double seconds);
  // Drops everything on the interface (the link is cut) until Restore().
  void Cut();
  void Restore();
  bool cut() const { return cut_; }

  // Packets the random-loss rules dropped so far (both directions).
  std::uint64_t RandomlyDropped() const;

 private:
  void Rule(const std::string& action, const std::string& chain, const std::string& match);

  std::string ns_;
  std::string interface_;
  bool cut_ = false;
};

// Path of handpick-netem-delay (compile definition of the test target).
std::string NetemDelayProgram();

}  // namespace handpick::network_testing
