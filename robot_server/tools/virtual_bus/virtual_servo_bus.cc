#include "robot_server/tools/virtual_bus/virtual_servo_bus.h"

#include <charconv>
#include <set>
#include <stdexcept>

#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/hardware/dynamixel/packet_codec.h"

namespace handpick::hardware::dynamixel {
namespace {

std::uint8_t InstructionError(Protocol protocol) { return protocol == Protocol::kV1 ? 0x40 : 0x02; }
std::uint8_t RangeError(Protocol protocol) { return protocol == Protocol::kV1 ? 0x08 : 0x04; }

// Address or length field `index` (0 = first) of a READ / SYNC header.
std::uint16_t Field(const Packet& packet, std::size_t index) {
  const std::size_t width = AddressBytes(packet.protocol);
  return static_cast<std::uint16_t>(ReadLe(packet.parameters().subspan(index * width), width));
}

}  // namespace

std::vector<ServoSpec> ParseServoSpec(std::string_view spec) {
  std::vector<ServoSpec> servos;
  std::set<int> ids;
  while (!spec.empty()) {
    const std::size_t comma = spec.find(',');
    const std::string_view entry = spec.substr(0, comma);
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    const std::size_t colon = entry.find(':');
    int id = -1;
    const std::string_view id_text = entry.substr(0, colon);
    const auto parsed = std::from_chars(id_text.data(), id_text.data() + id_text.size(), id);
    const ServoModel* model =
        colon == std::string_view::npos ? nullptr : FindModel(entry.substr(colon + 1));
    if (parsed.ec != std::errc() || parsed.ptr != id_text.data() + id_text.size() || id < 0 ||
        id > 252 || model == nullptr || !ids.insert(id).second) {
      throw std::invalid_argument("bad servo entry \"" + std::string(entry) +
                                  "\": use ID:MODEL with a unique ID 0–252 and MODEL one of "
                                  "mx28-p1, mx28-p2, ax12a (e.g. 1:mx28-p1,4:ax12a)");
    }
    servos.push_back({static_cast<std::uint8_t>(id), model});
  }
  if (servos.empty()) throw std::invalid_argument("the servo list is empty");
  return servos;
}

std::vector<ServoSpec> DefaultChain() {
  return ParseServoSpec("1:mx28-p1,2:mx28-p1,3:mx28-p1,4:ax12a");
}

VirtualServoBus::VirtualServoBus(const std::vector<ServoSpec>& servos, std::uint32_t seed)
    : rng_(seed) {
  for (const ServoSpec& spec : servos) servos_.emplace_back(*spec.model, spec.id);
}

VirtualServo* VirtualServoBus::Find(std::uint8_t id) {
  for (VirtualServo& servo : servos_) {
    if (servo.id() == id) return &servo;
  }
  return nullptr;
}

void VirtualServoBus::Advance(double dt_s) {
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
    if (servo.protocol() != instruction.protocol) continue;  // other protocol: not for it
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
    if (servo != nullptr && servo->protocol() == instruction.protocol) {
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
    if (servo == nullptr || servo->protocol() != instruction.protocol ||
        !servo->model().supports_bulk_read) {
      return;
    }
    const std::uint16_t address = bulk ? params[at + 2] : Field(instruction, 0);
    const std::uint16_t length = bulk ? params[at] : Field(instruction, 1);
    if (!ReadReply(*servo, instruction.instruction, address, length, plan)) return;
  }
}

}  // namespace handpick::hardware::dynamixel
