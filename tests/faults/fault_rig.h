// The rig of the fault tests: handpick-virtual-bus with its fault-control socket, robot_server
// on it over the real serial driver (so servo positions survive a robot restart), an in-process
// command sender, and the virtual bus's own view of the servos as the uncorrupted reference.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/dds/participant.h"
#include "shared/dds/writer.h"
#include "tests/support/child_process.h"

namespace handpick::fault_testing {

using handpick::testing::ChildProcess;

// One line-oriented connection to a virtual bus's --control socket.
class VirtualBusControl {
 public:
  // Connects, retrying until `timeout`; throws std::runtime_error naming the socket.
  VirtualBusControl(const std::filesystem::path& socket, std::chrono::milliseconds timeout);
  ~VirtualBusControl();
  VirtualBusControl(const VirtualBusControl&) = delete;
  VirtualBusControl& operator=(const VirtualBusControl&) = delete;

  // Sends one command; its answer up to and including the final "ok" or "error: …" line.
  std::string Command(const std::string& line);

 private:
  std::string ReadAnswer();
  int fd_ = -1;
  std::string buffered_;
};

// What the virtual bus says about one servo ("status" command).
struct ServoTruth {
  long position_ticks = 0;
  long goal_ticks = 0;
  int torque = 0;
};
// Servo id → truth, parsed from a "status" answer.
std::map<int, ServoTruth> ParseBusStatus(const std::string& status);

// Joint angles (rad) of servo ticks by the default configuration's servo channels, joint order.
std::vector<double> TicksToJointRad(const std::map<int, ServoTruth>& truth, bool goals);

// handpick-virtual-bus at `link` with a control socket at `control`; waits until it serves.
// `extra` are further handpick-virtual-bus arguments (e.g. "--arm-gravity").
std::unique_ptr<ChildProcess> StartControlledBus(const std::filesystem::path& link,
                                                 const std::filesystem::path& control,
                                                 const std::vector<std::string>& extra = {});

// Sends operator commands as one station session, like operator_station does.
class CommandSender {
 public:
  CommandSender(std::uint32_t domain, const std::string& robot_id);
  // Waits until the robot's command reader is matched, so a command is not sent into the void.
  bool WaitForRobot(std::chrono::milliseconds timeout) const;
  // Writes one command; false when the write failed.
  bool Send(handpick_CommandKind kind);

 private:
  dds::Participant participant_;
  dds::Writer<handpick_OperatorCommand> writer_;
  std::string robot_id_;
  std::uint64_t session_id_;
  std::uint64_t seq_ = 0;
};

// Largest |a[i] - b[i]|.
double MaxDifference(const std::vector<double>& a, const std::vector<double>& b);
// Goals (goals = true) or measured positions of a joint state, joint order.
std::vector<double> JointValues(const handpick_JointState& state, bool goals);

}  // namespace handpick::fault_testing
