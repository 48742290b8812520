// Serves a VirtualServoBus on a pseudo-terminal, so the real serial driver talks to it as to
// a USB adapter: PATH links to the pty's slave, replies honour each servo's return delay and
// (optionally) the wire time of every frame at the baud rate, and an optional Unix socket
// takes fault commands (fault_commands.h) one per line.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "robot_server/hardware/dynamixel/stream_decoder.h"
#include "robot_server/tools/virtual_bus/virtual_servo_bus.h"

namespace handpick::hardware::dynamixel {

struct VirtualBusOptions {
  std::string link_path;         // symlink to the pty slave; empty = none
  std::string control_path;      // Unix socket for fault commands; empty = none
  std::uint32_t baud = 1000000;  // bit/s of the emulated line
  bool pace_wire_time = true;    // delay frames by their time on the wire at `baud`
  bool echo = false;             // echo received bytes back like a half-duplex adapter
  // Servos hear only the rate their baud_rate item selects, read from the host's pty
  // settings (so a servo moved to another rate by set-baud goes quiet until the host follows).
  bool emulate_baud = false;
  // The first four servos carry the arm of `robot_config` and report its gravity load (see
  // VirtualServoBus::CarryArm), so a host configured otherwise sees loads that disagree.
  bool arm_gravity = false;
  std::optional<std::filesystem::path> robot_config;  // nullopt = the built-in defaults
  std::vector<ServoSpec> servos = DefaultChain();
  std::uint32_t seed = 1;  // corruption randomness
};

class VirtualBusServer {
 public:
  explicit VirtualBusServer(VirtualBusOptions options);
  ~VirtualBusServer();
  VirtualBusServer(const VirtualBusServer&) = delete;
  VirtualBusServer& operator=(const VirtualBusServer&) = delete;

  // Creates the pty (raw mode), the link and the control socket, and starts serving.
  // Throws std::runtime_error saying what failed.
  void Start();
  // Stops serving and removes the link and the socket.
  void Stop();

  // The pty slave's path, e.g. /dev/pts/3.
  const std::string& slave_path() const { return slave_path_; }
  // Runs one fault command (see fault_commands.h) and returns its answer.
  std::string Command(std::string_view line);
  // Runs `action` on the bus under the server's lock.
  void WithBus(const std::function<void(VirtualServoBus&)>& action);

 private:
  void Serve();
  void ServeBytes(std::span<const std::uint8_t> bytes);
  void Answer(const Packet& instruction);
  void AdvancePhysics();
  void ServeControl();
  void OpenControlSocket();
  void SleepUntil(std::chrono::steady_clock::time_point when) const;
  std::chrono::nanoseconds WireTime(std::size_t bytes) const;

  VirtualBusOptions options_;
  VirtualServoBus bus_;
  std::mutex mutex_;
  StreamDecoder decoder_;
  ReplyPlan plan_;
  int master_fd_ = -1;
  int slave_fd_ = -1;  // kept open so the master never sees a hang-up between clients
  int control_fd_ = -1;
  int client_fd_ = -1;
  int wake_fd_ = -1;
  std::string client_line_;
  std::string slave_path_;
  std::atomic<bool> running_{false};
  std::thread thread_;
  std::chrono::steady_clock::time_point last_advance_;
  std::chrono::steady_clock::time_point arrival_;
};

}  // namespace handpick::hardware::dynamixel
