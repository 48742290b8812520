// Two network namespaces, "operator" and "robot", joined by a veth pair with private /30
// addresses: two hosts on one machine. Names and addresses are unique per test process and
// case, so parallel tests never meet. Everything is removed when the object goes away.
#pragma once

#include <string>

namespace handpick::network_testing {

// Why namespace tests cannot run here ("" when they can): not root, or no `ip netns`.
std::string NamespaceSupportProblem();

class NamespacePair {
 public:
  // Creates the pair for `test_case` (0..63); throws std::runtime_error with the failing
  // command, after removing whatever it had created.
  explicit NamespacePair(int test_case);
  ~NamespacePair();
  NamespacePair(const NamespacePair&) = delete;
  NamespacePair& operator=(const NamespacePair&) = delete;

  const std::string& operator_ns() const { return operator_ns_; }
  const std::string& robot_ns() const { return robot_ns_; }
  // Addresses (no prefix length) and interface names of the two veth ends.
  const std::string& operator_address() const { return operator_address_; }
  const std::string& robot_address() const { return robot_address_; }
  const std::string& robot_interface() const { return robot_interface_; }

  // Removes namespaces this test program left behind when a run was killed (their process id
  // no longer exists).
  static void RemoveStale();

 private:
  void Create();
  void Remove() noexcept;

  std::string operator_ns_;
  std::string robot_ns_;
  std::string operator_interface_;
  std::string robot_interface_;
  std::string operator_address_;
  std::string robot_address_;
};

}  // namespace handpick::network_testing
