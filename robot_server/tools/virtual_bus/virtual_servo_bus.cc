#include "robot_server/tools/virtual_bus/virtual_servo_bus.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/hardware/dynamixel/packet_codec.h"
#include "robot_server/hardware/joint_servo_config.h"

namespace handpick::hardware::dynamixel {
namespace {

std::uint8_t InstructionError(Protocol protocol) { return protocol == Protocol::kV1 ? 0x40 : 0x02; }
std::uint8_t RangeError(Protocol protocol) { return protocol == Protocol::kV1 ? 0x08 : 0x04; }

// Address or length field `index` (0 = first) of a READ / SYNC header.
std::uint16_t Field(const Packet& packet, std::size_t index) {
  const std::size_t width = AddressBytes(packet.protocol);
  return static_cast<std::uint16_t>(ReadLe(packet.parameters().subspan(index * width), width));
}

// `text` as a whole number.
template <typename Number>
bool ParseWhole(std::string_view text, Number* out) {
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), *out);
  return parsed.ec == std::errc() && parsed.ptr == text.data() + text.size();
}

// One "ID:MODEL[:RATE][:unplugged]" entry; nullopt when malformed.
std::optional<ServoSpec> ParseServoEntry(std::string_view entry) {
  std::vector<std::string_view> parts;
  for (std::size_t colon; (colon = entry.find(':')) != std::string_view::npos;) {
    parts.push_back(entry.substr(0, colon));
    entry.remove_prefix(colon + 1);
  }
  parts.push_back(entry);
  if (parts.size() < 2 || parts.size() > 4) return std::nullopt;
  ServoSpec spec;
  int id = -1;
  if (!ParseWhole(parts[0], &id) || id < 0 || id > 252) return std::nullopt;
  spec.id = static_cast<std::uint8_t>(id);
  spec.model = FindModel(parts[1]);
  if (spec.model == nullptr) return std::nullopt;
  for (std::size_t i = 2; i < parts.size(); ++i) {
    if (parts[i] == "unplugged") {
      spec.unplugged = true;
    } else if (!ParseWhole(parts[i], &spec.baud) ||
               !BpsToBaudCode(spec.model->protocol, spec.baud)) {
      return std::nullopt;
    }
  }
  return spec;
}

}  // namespace

std::vector<ServoSpec> ParseServoSpec(std::string_view spec) {
  std::vector<ServoSpec> servos;
  std::set<std::pair<int, std::uint32_t>> plugged;  // (id, rate): one id per rate
  while (!spec.empty()) {
    const std::size_t comma = spec.find(',');
    const std::string_view entry = spec.substr(0, comma);
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    const std::optional<ServoSpec> servo = ParseServoEntry(entry);
    if (!servo || (!servo->unplugged && !plugged.insert({servo->id, servo->baud}).second)) {
      throw std::invalid_argument(
          "bad servo entry \"" + std::string(entry) +
          "\": use ID:MODEL[:RATE][:unplugged] with an ID 0–252 unique among plugged servos of one "
          "rate, "
          "MODEL one of mx28-p1, mx28-p2, ax12a and RATE a baud rate the model supports (e.g. "
          "1:mx28-p1,4:ax12a:57600,1:ax12a:unplugged)");
    }
    servos.push_back(*servo);
  }
  if (servos.empty()) throw std::invalid_argument("the servo list is empty");
  return servos;
}

std::vector<ServoSpec> DefaultChain() {
  return ParseServoSpec("1:mx28-p1,2:mx28-p1,3:mx28-p1,4:ax12a");
}

VirtualServoBus::VirtualServoBus(const std::vector<ServoSpec>& servos, std::uint32_t seed,
                                 std::uint32_t baud)
    : rng_(seed) {
  for (const ServoSpec& spec : servos) {
    VirtualServo& servo = servos_.emplace_back(*spec.model, spec.id);
    const auto code = BpsToBaudCode(spec.model->protocol, spec.baud != 0 ? spec.baud : baud);
    if (code) servo.Set(Item::kBaudRate, *code);
    servo.faults().unplugged = spec.unplugged;
  }
}

bool VirtualServoBus::Hears(const VirtualServo& servo) const {
  if (servo.faults().unplugged) return false;
  if (line_baud_ == 0) return true;
  const double mismatch = std::abs(static_cast<double>(servo.baud_bps()) - line_baud_);
  return mismatch <= 0.03 * line_baud_;
}

VirtualServo* VirtualServoBus::Find(std::uint8_t id) {
  for (VirtualServo& servo : servos_) {
    if (servo.id() == id && !servo.faults().unplugged) return &servo;
  }
  return nullptr;
}

void VirtualServoBus::CarryArm(const config::ServoBusConfig& mounting,
                               const ArmGeometry& geometry) {
  gravity_.emplace(mounting, geometry);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const config::JointServoConfig& joint = JointServoConfigOf(mounting, static_cast<Joint>(j));
    mounts_[j] = {static_cast<double>(joint.zero_offset_ticks()), joint.direction()};
  }
}

void VirtualServoBus::ApplyArmGravity() {
  if (!gravity_ || servos_.size() < kJointCount) return;
  std::array<double, kJointCount> joint_rad{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const VirtualServo& servo = servos_[j];
    joint_rad[j] = mounts_[j].direction * (servo.position_ticks() - mounts_[j].zero_ticks) *
                   servo.model().radians_per_tick();
  }
  const auto loads = gravity_->Loads(joint_rad);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    servos_[j].SetGravityLoad(mounts_[j].direction * loads[j]);  // in the servo's own sense
  }
}

void VirtualServoBus::Advance(double dt_s) {
  ApplyArmGravity();
  for (VirtualServo& servo : servos_) servo.Advance(dt_s);
}

void VirtualServoBus::Corrupt(std::span<std::uint8_t> frame) {
  if (corrupt_probability_ <= 0) return;
  std::bernoulli_distribution hit(corrupt_probability_);
  for (std::uint8_t& byte : frame) {
    if (hit(rng_)) byte ^= static_cast<std::uint8_t>(1u << (rng_() % 8));
  }
}

void VirtualServoBus::Handle(const Packet& instruction, ReplyPlan* plan) {
  plan->count = 0;
  ++instructions_handled_;
  if (instruction.instruction == kSyncWrite) return HandleSyncWrite(instruction);
  if (instruction.instruction == kBulkRead || instruction.instruction == kSyncRead) {
    return HandleGroupRead(instruction, plan);
  }
  for (VirtualServo& servo : servos_) {
    if (servo.protocol() != instruction.protocol || !Hears(servo)) continue;
    if (servo.id() == instruction.id || instruction.id == kBroadcastId) {
      HandleSingle(servo, instruction, plan);
    }
  }
}

bool VirtualServoBus::Reply(VirtualServo& servo, std::uint8_t id, std::uint8_t error,
                            std::span<const std::uint8_t> data, ReplyPlan* plan) {
  if (servo.faults().silent || plan->count == ReplyPlan::kMaxReplies) return false;
  if (servo.faults().wrong_id) id ^= 0x80;
  PlannedReply& reply = plan->replies[plan->count];
  reply.size = EncodeFrame(MakeStatus(servo.protocol(), id, servo.StatusError(error), data),
                           PacketKind::kStatus, reply.frame);
  reply.delay_us = servo.return_delay_us() + servo.faults().extra_delay_us;
  ++plan->count;
  return true;
}

bool VirtualServoBus::ReadReply(VirtualServo& servo, std::uint8_t instruction,
                                std::uint16_t address, std::uint16_t length, ReplyPlan* plan) {
  (void)instruction;
  std::array<std::uint8_t, 256> data{};
  if (!servo.Read(address, length, data)) {
    return Reply(servo, servo.id(), RangeError(servo.protocol()), {}, plan);
  }
  servo.FalsifyReading(address, length, data);
  return Reply(servo, servo.id(), 0, {data.data(), length}, plan);
}

void VirtualServoBus::HandleSingle(VirtualServo& servo, const Packet& instruction,
                                   ReplyPlan* plan) {
  const bool broadcast = instruction.id == kBroadcastId;
  const bool acknowledge = !broadcast && servo.status_return_level() >= 2;
  const std::size_t width = AddressBytes(instruction.protocol);
  switch (instruction.instruction) {
    case kPing: {
      if (broadcast && servo.protocol() == Protocol::kV1) return;
      std::uint8_t info[3] = {};
      WriteLe(servo.Get(Item::kModelNumber), 2, info);
      info[2] = static_cast<std::uint8_t>(servo.Get(Item::kFirmwareVersion));
      Reply(servo, servo.id(), 0, {info, servo.protocol() == Protocol::kV2 ? 3u : 0u}, plan);
      return;
    }
    case kRead:
      if (broadcast || servo.status_return_level() < 1) return;
      if (instruction.param_count != 2 * width) {
        Reply(servo, servo.id(), InstructionError(servo.protocol()), {}, plan);
        return;
      }
      ReadReply(servo, kRead, Field(instruction, 0), Field(instruction, 1), plan);
      return;
    case kWrite: {
      if (instruction.param_count <= width) return;
      const std::uint8_t id_before = servo.id();  // an ID change is acknowledged by the old id
      const std::uint8_t error =
          servo.Write(Field(instruction, 0), instruction.parameters().subspan(width));
      if (acknowledge) Reply(servo, id_before, error, {}, plan);
      return;
    }
    case kReboot:
      servo.Reboot();
      if (!broadcast) Reply(servo, servo.id(), 0, {}, plan);
      return;
    default:
      if (acknowledge) Reply(servo, servo.id(), InstructionError(servo.protocol()), {}, plan);
  }
}

void VirtualServoBus::HandleSyncWrite(const Packet& instruction) {
  const std::size_t width = AddressBytes(instruction.protocol);
  if (instruction.param_count < 2 * width) return;
  const std::uint16_t address = Field(instruction, 0);
  const std::uint16_t length = Field(instruction, 1);
  const auto params = instruction.parameters();
  for (std::size_t at = 2 * width; at + 1 + length <= params.size(); at += 1 + length) {
    VirtualServo* servo = Find(params[at]);
    if (servo != nullptr && servo->protocol() == instruction.protocol && Hears(*servo)) {
      servo->Write(address, params.subspan(at + 1, length));
    }
  }
}

void VirtualServoBus::HandleGroupRead(const Packet& instruction, ReplyPlan* plan) {
  const auto params = instruction.parameters();
  const bool bulk = instruction.protocol == Protocol::kV1 && instruction.instruction == kBulkRead;
  const bool sync = instruction.protocol == Protocol::kV2 && instruction.instruction == kSyncRead;
  if (!bulk && !sync) return;  // 2.0 bulk read is not emulated
  const std::size_t first = bulk ? 1 : 4, stride = bulk ? 3 : 1;
  // Each servo answers after the previous one's reply; a missing reply stops the chain.
  for (std::size_t at = first; at + stride <= params.size(); at += stride) {
    VirtualServo* servo = Find(params[bulk ? at + 1 : at]);
    if (servo == nullptr || servo->protocol() != instruction.protocol || !Hears(*servo) ||
        !servo->model().supports_bulk_read) {
      return;
    }
    const std::uint16_t address = bulk ? params[at + 2] : Field(instruction, 0);
    const std::uint16_t length = bulk ? params[at] : Field(instruction, 1);
    if (!ReadReply(*servo, instruction.instruction, address, length, plan)) return;
  }
}

}  // namespace handpick::hardware::dynamixel
