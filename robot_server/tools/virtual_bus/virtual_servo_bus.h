// A chain of emulated servos on one line, speaking Protocol 1.0 and 2.0: answers each
// instruction packet with the status packets real servos would send (PING, READ, WRITE,
// SYNC WRITE, BULK READ on 1.0 MX, SYNC READ on 2.0, REBOOT), with faults applied.
// Pure logic: the pty server decides when the planned replies go out.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/dynamixel/protocol.h"
#include "robot_server/hardware/sim/arm_gravity_model.h"
#include "robot_server/tools/virtual_bus/virtual_servo.h"

namespace handpick::hardware::dynamixel {

struct ServoSpec {
  std::uint8_t id = 1;
  const ServoModel* model = nullptr;
  std::uint32_t baud = 0;  // the servo's starting line rate, bit/s; 0 = the bus's rate
  bool unplugged = false;  // starts off the line (see the "plug" command)
};

// "1:mx28-p1,2:mx28-p1,3:mx28-p2,4:ax12a", each entry optionally followed by ":RATE" (its
// baud rate, bit/s) and ":unplugged". Ids are unique among the plugged servos of one rate
// (unplugged ones may share one, like new servos at their factory id). Throws std::invalid_argument
// naming the bad entry.
std::vector<ServoSpec> ParseServoSpec(std::string_view spec);
// The seed's arm: ids 1–3 MX-28 (Protocol 1.0), id 4 AX-12A.
std::vector<ServoSpec> DefaultChain();

// One status frame to send, `delay_us` after the previous one ended.
struct PlannedReply {
  std::array<std::uint8_t, kMaxFrameBytes> frame{};
  std::size_t size = 0;
  std::uint32_t delay_us = 0;
};

struct ReplyPlan {
  static constexpr std::size_t kMaxReplies = 16;
  std::array<PlannedReply, kMaxReplies> replies{};
  std::size_t count = 0;
};

class VirtualServoBus {
 public:
  // `baud` is the line's rate, bit/s: each servo's baud_rate item starts at it unless its
  // spec names another.
  explicit VirtualServoBus(const std::vector<ServoSpec>& servos, std::uint32_t seed = 1,
                           std::uint32_t baud = 1000000);

  // The first four servos of the chain carry an arm (waist, shoulder, elbow, wrist pitch),
  // mounted as `mounting`'s zero offsets and directions say (the physical truth, whatever a
  // host configures): each reports its joint's gravity load by the arm's model.
  void CarryArm(const config::ServoBusConfig& mounting, const ArmGeometry& geometry);
  // Plans the replies to `instruction` (and applies its writes).
  void Handle(const Packet& instruction, ReplyPlan* plan);
  // Advances every servo's physics.
  void Advance(double dt_s);
  // Flips bytes of `frame` with the configured probability per byte.
  void Corrupt(std::span<std::uint8_t> frame);

  // The plugged servo with `id` (at any rate), or nullptr.
  VirtualServo* Find(std::uint8_t id);
  // Host's current line rate, bit/s: only servos set to it (±3 %) hear instructions, as on a
  // real line; 0 = every servo hears every rate (no baud emulation).
  void set_line_baud(std::uint32_t bps) { line_baud_ = bps; }
  std::vector<VirtualServo>& servos() { return servos_; }
  void set_corrupt_probability(double p) { corrupt_probability_ = p; }
  double corrupt_probability() const { return corrupt_probability_; }
  std::uint64_t instructions_handled() const { return instructions_handled_; }
  // Whether `servo` is on the line and set to the line's rate.
  bool Hears(const VirtualServo& servo) const;

 private:
  bool Reply(VirtualServo& servo, std::uint8_t id, std::uint8_t error,
             std::span<const std::uint8_t> data, ReplyPlan* plan);
  void HandleSingle(VirtualServo& servo, const Packet& instruction, ReplyPlan* plan);
  void HandleSyncWrite(const Packet& instruction);
  void HandleGroupRead(const Packet& instruction, ReplyPlan* plan);
  bool ReadReply(VirtualServo& servo, std::uint8_t instruction, std::uint16_t address,
                 std::uint16_t length, ReplyPlan* plan);

  struct Mount {
    double zero_ticks = 0;
    int direction = 1;
  };
  void ApplyArmGravity();
  std::vector<VirtualServo> servos_;
  std::optional<GravityLoadModel> gravity_;
  std::array<Mount, kJointCount> mounts_{};
  std::uint32_t line_baud_ = 0;
  double corrupt_probability_ = 0;
  std::mt19937 rng_;
  std::uint64_t instructions_handled_ = 0;
};

}  // namespace handpick::hardware::dynamixel
