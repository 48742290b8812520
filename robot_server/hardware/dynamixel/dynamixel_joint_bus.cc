#include "robot_server/hardware/dynamixel/dynamixel_joint_bus.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/hardware/dynamixel/serial_port.h"
#include "robot_server/hardware/dynamixel/servo_access.h"
#include "shared/logging/logging.h"

namespace handpick::hardware::dynamixel {
namespace {

constexpr Item kFeedbackItems[] = {Item::kPresentPosition, Item::kPresentSpeed, Item::kPresentLoad,
                                   Item::kPresentVoltage, Item::kPresentTemperature};
constexpr std::size_t kBulkGroup = 0, kSingleGroup = 1, kSyncGroup = 2;

std::string_view ProtocolName(Protocol protocol) {
  return protocol == Protocol::kV1 ? "1.0" : "2.0";
}

bool Answered(BusStatus status) {
  return status == BusStatus::kOk || status == BusStatus::kServoError;
}

// Only what the line may have garbled is worth another try; other outcomes are final.
bool WorthRetrying(BusStatus status) {
  return status == BusStatus::kTimeout || status == BusStatus::kCorrupt;
}

// Rounding of the position reading and of the servo's own motion between two reads.
constexpr double kReadingToleranceTicks = 3;

LinkTiming TimingFrom(const config::ServoBusConfig& bus) {
  LinkTiming timing;
  timing.return_delay_us = bus.return_delay_us();
  timing.margin_us = bus.reply_timeout_margin_us();
  timing.discard_echo = bus.discard_echo();
  return timing;
}

}  // namespace

std::unique_ptr<DynamixelJointBus> DynamixelJointBus::Create(const config::ServoBusConfig& bus) {
  SerialOptions options;
  options.device = bus.device();
  options.baud = bus.baud();
  options.exclusive = bus.exclusive();
  options.low_latency = bus.low_latency();
  options.warn_latency_timer_above_ms = static_cast<int>(bus.warn_latency_timer_above_ms());
  return std::make_unique<DynamixelJointBus>(bus, std::make_unique<SerialPort>(options));
}

DynamixelJointBus::DynamixelJointBus(const config::ServoBusConfig& bus,
                                     std::unique_ptr<TransportInterface> transport)
    : channels_(ChannelsFromConfig(bus)),
      baud_(bus.baud()),
      max_consecutive_failures_(bus.max_consecutive_failures()),
      return_delay_us_(bus.return_delay_us()),
      bring_up_retries_(bus.bring_up_retries()),
      reading_speed_margin_(bus.reading_speed_margin()),
      transport_(std::move(transport)),
      link_(transport_.get(), TimingFrom(bus)) {
  BuildGroups();
}

DynamixelJointBus::~DynamixelJointBus() { Close(); }

void DynamixelJointBus::BuildGroups() {
  groups_[kBulkGroup].protocol = Protocol::kV1;
  groups_[kBulkGroup].together = true;
  groups_[kSingleGroup].protocol = Protocol::kV1;
  groups_[kSyncGroup].protocol = Protocol::kV2;
  groups_[kSyncGroup].together = true;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const ServoModel& model = *channels_[i].model;
    const std::size_t which = model.protocol == Protocol::kV2 ? kSyncGroup
                              : model.supports_bulk_read      ? kBulkGroup
                                                              : kSingleGroup;
    ReadGroup& group = groups_[which];
    group.slots[group.count].id = channels_[i].id;
    group.slots[group.count].expected_bytes = LayoutOf(model).length;
    group.joints[group.count++] = i;
  }
}

DynamixelJointBus::FeedbackLayout DynamixelJointBus::LayoutOf(const ServoModel& model) const {
  std::uint16_t begin = 0xFFFF, end = 0;
  for (Item item : kFeedbackItems) {
    const ControlItem& entry = model.Get(item);
    begin = std::min(begin, entry.address);
    end = std::max<std::uint16_t>(end, entry.address + entry.size);
  }
  return {begin, static_cast<std::uint16_t>(end - begin)};
}

double DynamixelJointBus::Track(double wire_us) {
  wire_time_us_ += wire_us;
  return wire_us;
}

BusStatus DynamixelJointBus::Configure() {
  Close();
  auto log = logging::Get("servo.bus");
  if (transport_->Open() != IoStatus::kOk) {
    log->error("{}", transport_->last_error());
    return BusStatus::kIoError;
  }
  feedback_ = {};
  checks_ = {};
  bring_up_failures_.clear();
  // Every servo is tried, so the report names all of those that did not come up.
  BusStatus first_failure = BusStatus::kOk;
  for (const ServoChannel& channel : channels_) {
    const BusStatus status = ConfigureServo(channel);
    if (first_failure == BusStatus::kOk) first_failure = status;
  }
  if (first_failure != BusStatus::kOk) {
    transport_->Close();
    return first_failure;
  }
  state_ = BusState::kConfigured;
  log->info("{}: {} servos configured at {} bit/s", name(), kJointCount, baud_);
  return BusStatus::kOk;
}

template <typename Exchange>
BusStatus DynamixelJointBus::Retried(Exchange exchange) {
  BusStatus status = exchange();
  for (std::uint32_t retry = 0; retry < bring_up_retries_ && WorthRetrying(status); ++retry) {
    ++bring_up_retries_used_;
    status = exchange();
  }
  return status;
}

void DynamixelJointBus::NoteBringUpFailure(const ServoChannel& channel, const std::string& what) {
  logging::Get("servo.bus")
      ->error("{}: joint {} (id {}): {}", name(), JointName(channel.joint), channel.id, what);
  if (!bring_up_failures_.empty()) bring_up_failures_ += "; ";
  bring_up_failures_ += fmt::format("{} (id {}): {}", JointName(channel.joint), channel.id, what);
}

BusStatus DynamixelJointBus::IdentifyServo(const ServoChannel& channel) {
  const ServoModel& model = *channel.model;
  PingInfo info;
  // A wrong model number is believed only when a second read says the same.
  for (int read = 0; read < 2; ++read) {
    const BusStatus ping =
        Retried([&] { return PingServo(link_, model.protocol, channel.id, &info); });
    if (!Answered(ping)) {
      NoteBringUpFailure(
          channel, fmt::format("no servo answered (Protocol {}, {} bit/s) in {} tries: {}; check "
                               "power, wiring, id and baud rate with `handpick-dxl scan`",
                               ProtocolName(model.protocol), baud_, bring_up_retries_ + 1,
                               BusStatusName(ping)));
      return ping == BusStatus::kTimeout ? BusStatus::kNotFound : ping;
    }
    if (info.model_number == model.model_number) return BusStatus::kOk;
  }
  NoteBringUpFailure(
      channel,
      fmt::format("the servo is model number {}, but the configuration says {} "
                  "({}); fix servo_bus.{}.model",
                  info.model_number, model.display, model.model_number, JointName(channel.joint)));
  return BusStatus::kNotFound;
}

BusStatus DynamixelJointBus::ConfigureServo(const ServoChannel& channel) {
  BusStatus status = IdentifyServo(channel);
  if (status != BusStatus::kOk) return status;
  const ServoModel& model = *channel.model;
  // Torque off first: Protocol 2.0 refuses EEPROM writes while torque is on.
  status = Retried([&] {
    return WriteItem(link_, model.protocol, channel.id, model.Get(Item::kTorqueEnable), 0);
  });
  if (status == BusStatus::kOk) {
    status = WriteIfDifferent(channel, Item::kReturnDelayTime, return_delay_us_ / 2);
  }
  if (status == BusStatus::kOk)
    status = WriteIfDifferent(channel, Item::kMinPositionLimit,
                              static_cast<std::uint32_t>(channel.min_ticks));
  if (status == BusStatus::kOk)
    status = WriteIfDifferent(channel, Item::kMaxPositionLimit,
                              static_cast<std::uint32_t>(channel.max_ticks));
  if (status != BusStatus::kOk) {
    NoteBringUpFailure(
        channel, fmt::format("setting it up (read or write of a setting) failed in {} tries: {}",
                             bring_up_retries_ + 1, BusStatusName(status)));
  }
  return status;
}

BusStatus DynamixelJointBus::WriteIfDifferent(const ServoChannel& channel, Item item,
                                              std::uint32_t value) {
  // EEPROM items wear out: write only what differs.
  const ControlItem& entry = channel.model->Get(item);
  const Protocol protocol = channel.model->protocol;
  std::uint32_t current = 0;
  const BusStatus read =
      Retried([&] { return ReadItem(link_, protocol, channel.id, entry, &current); });
  if (read != BusStatus::kOk) return read;
  if (current == value) return BusStatus::kOk;
  return Retried([&] { return WriteItem(link_, protocol, channel.id, entry, value); });
}

BusStatus DynamixelJointBus::ReadEveryJoint() {
  std::array<bool, kJointCount> read{};
  for (std::uint32_t round = 0; round <= bring_up_retries_; ++round) {
    ReadAll();
    bool all = true;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      read[i] = read[i] || !feedback_[i].stale;
      all = all && read[i];
    }
    if (round > 0) ++bring_up_retries_used_;
    if (all) return BusStatus::kOk;
  }
  BusStatus first_failure = BusStatus::kOk;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (read[i]) continue;
    NoteBringUpFailure(channels_[i],
                       fmt::format("torque stays off: its position read failed in {} tries: {}",
                                   bring_up_retries_ + 1, BusStatusName(feedback_[i].last_status)));
    if (first_failure == BusStatus::kOk) first_failure = feedback_[i].last_status;
  }
  return first_failure;
}

BusStatus DynamixelJointBus::SetTorque(bool on) {
  if (state_ == BusState::kUnconfigured) return BusStatus::kWrongState;
  if (!on) {
    const BusStatus status = SyncWriteTorque(false);
    if (status == BusStatus::kOk) state_ = BusState::kConfigured;
    return status;
  }
  // Hold where the arm is: goal = present position before the motors get power.
  bring_up_failures_.clear();
  BusStatus status = ReadEveryJoint();
  if (status != BusStatus::kOk) return status;
  std::array<std::uint32_t, kJointCount> positions{}, speeds{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    // Every joint just answered: failures of the bring-up's noisy reads are no fault.
    feedback_[i].consecutive_failures = 0;
    feedback_[i].faulted = false;
    positions[i] = static_cast<std::uint32_t>(present_ticks_[i]);
    feedback_[i].goal_rad = channels_[i].TicksToJoint(present_ticks_[i]);
  }
  for (Protocol protocol : {Protocol::kV1, Protocol::kV2}) {
    status = SyncWrite(protocol, Item::kGoalPosition, Item::kMovingSpeed, positions, speeds);
    if (status != BusStatus::kOk) return status;
  }
  status = SyncWriteTorque(true);
  if (status == BusStatus::kOk) state_ = BusState::kTorqueOn;
  return status;
}

BusStatus DynamixelJointBus::SyncWriteTorque(bool on) {
  std::array<std::uint32_t, kJointCount> values{};
  values.fill(on ? 1 : 0);
  for (Protocol protocol : {Protocol::kV1, Protocol::kV2}) {
    const BusStatus status =
        SyncWrite(protocol, Item::kTorqueEnable, Item::kTorqueEnable, values, values);
    if (status != BusStatus::kOk) return status;
  }
  return BusStatus::kOk;
}

BusStatus DynamixelJointBus::SyncWrite(
    Protocol protocol, Item first, Item second,
    const std::array<std::uint32_t, kJointCount>& first_values,
    const std::array<std::uint32_t, kJointCount>& second_values) {
  Packet packet;
  bool any = false;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const ServoModel& model = *channels_[i].model;
    if (model.protocol != protocol) continue;
    const ControlItem& a = model.Get(first);
    const ControlItem& b = model.Get(second);
    const std::uint16_t begin = std::min(a.address, b.address);
    const std::uint16_t length = first == second ? a.size : a.size + b.size;
    if (!any) packet = MakeSyncWrite(protocol, begin, length);
    any = true;
    std::array<std::uint8_t, 8> data{};
    WriteLe(first_values[i], a.size, data.data() + (a.address - begin));
    if (first != second) WriteLe(second_values[i], b.size, data.data() + (b.address - begin));
    if (!AddSyncWriteEntry(&packet, channels_[i].id, {data.data(), length})) {
      return BusStatus::kInvalidArgument;  // models of one protocol with different layouts
    }
  }
  if (!any) return BusStatus::kOk;
  const BusStatus status = link_.Send(packet);
  Track(link_.last_wire_time_us());
  return status;
}

BusStatus DynamixelJointBus::WriteGoals(const JointGoals& goals) {
  if (state_ != BusState::kTorqueOn) return BusStatus::kWrongState;
  std::array<std::uint32_t, kJointCount> positions{}, speeds{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const ServoChannel& channel = channels_[i];
    const JointGoal& goal = goals[i];
    if (!std::isfinite(goal.position_rad) || !std::isfinite(goal.speed_rad_s) ||
        goal.speed_rad_s < 0) {
      return BusStatus::kInvalidArgument;
    }
    const double ticks = std::round(channel.JointToTicks(goal.position_rad));
    if (ticks < channel.min_ticks || ticks > channel.max_ticks) return BusStatus::kInvalidArgument;
    positions[i] = static_cast<std::uint32_t>(ticks);
    speeds[i] = RadPerSecondToSpeedRaw(*channel.model, goal.speed_rad_s);
  }
  for (Protocol protocol : {Protocol::kV1, Protocol::kV2}) {
    const BusStatus status =
        SyncWrite(protocol, Item::kGoalPosition, Item::kMovingSpeed, positions, speeds);
    if (status != BusStatus::kOk) return status;
  }
  for (std::size_t i = 0; i < kJointCount; ++i) feedback_[i].goal_rad = goals[i].position_rad;
  return BusStatus::kOk;
}

BusStatus DynamixelJointBus::ReadStates(JointFeedbacks* feedback) {
  if (state_ == BusState::kUnconfigured) return BusStatus::kWrongState;
  const BusStatus status = ReadAll();
  *feedback = feedback_;
  return status;
}

BusStatus DynamixelJointBus::ReadAll() {
  read_time_ = TransportInterface::Clock::now();
  for (ReadGroup& group : groups_) {
    if (group.count == 0) continue;
    if (group.together && group.count > 1) {
      ReadTogether(group);
    } else {
      for (std::size_t i = 0; i < group.count; ++i) ReadOne(group, i);
    }
  }
  BusStatus first_failure = BusStatus::kOk;
  for (ReadGroup& group : groups_) {
    for (std::size_t i = 0; i < group.count; ++i) {
      Apply(group, i);
      if (first_failure == BusStatus::kOk) first_failure = group.slots[i].status;
    }
  }
  return first_failure;
}

void DynamixelJointBus::ReadTogether(ReadGroup& group) {
  const FeedbackLayout layout = LayoutOf(*channels_[group.joints[0]].model);
  Packet request = group.protocol == Protocol::kV1 ? MakeBulkRead1()
                                                   : MakeSyncRead2(layout.address, layout.length);
  for (std::size_t i = 0; i < group.count; ++i) {
    if (group.protocol == Protocol::kV1) {
      AddBulkReadEntry(&request, group.slots[i].id, static_cast<std::uint8_t>(layout.address),
                       static_cast<std::uint8_t>(layout.length));
    } else {
      AddSyncReadId(&request, group.slots[i].id);
    }
  }
  link_.Exchange(request, {group.slots.data(), group.count});
  Track(link_.last_wire_time_us());
  // Each servo replies after the one before it; after a silent servo the rest stay quiet.
  bool chain_broken = false;
  for (std::size_t i = 0; i < group.count; ++i) {
    if (chain_broken && group.slots[i].status == BusStatus::kTimeout) ReadOne(group, i);
    chain_broken = chain_broken || !Answered(group.slots[i].status);
  }
}

void DynamixelJointBus::ReadOne(ReadGroup& group, std::size_t index) {
  const FeedbackLayout layout = LayoutOf(*channels_[group.joints[index]].model);
  ReplySlot& slot = group.slots[index];
  link_.Transact(MakeRead(group.protocol, slot.id, layout.address, layout.length), &slot);
  Track(link_.last_wire_time_us());
}

void DynamixelJointBus::CountFailure(JointFeedback& joint, BusStatus status) const {
  joint.last_status = status;
  joint.stale = true;
  ++joint.consecutive_failures;
  if (status == BusStatus::kTimeout) ++joint.timeouts;
  if (status == BusStatus::kCorrupt) ++joint.corrupt_replies;
  if (joint.consecutive_failures >= max_consecutive_failures_) joint.faulted = true;
}

void DynamixelJointBus::Apply(const ReadGroup& group, std::size_t index) {
  const std::size_t joint_index = group.joints[index];
  const ServoChannel& channel = channels_[joint_index];
  const ReplySlot& slot = group.slots[index];
  JointFeedback& joint = feedback_[joint_index];
  if (!Answered(slot.status)) return CountFailure(joint, slot.status);
  JointFeedback decoded = joint;
  std::int32_t ticks = 0;
  // A 1.0 checksum misses some multi-bit errors; impossible values expose most of them.
  if (!Decode(channel, slot, &decoded, &ticks)) return CountFailure(joint, BusStatus::kCorrupt);
  if (!Plausible(joint_index, ticks)) {
    ++joint.implausible_readings;
    return CountFailure(joint, BusStatus::kCorrupt);
  }
  joint = decoded;
  present_ticks_[joint_index] = ticks;
  joint.last_status = slot.status;
  joint.stale = false;
  joint.consecutive_failures = 0;
  joint.error_bits = ErrorBitsFromStatus(group.protocol, slot.error);
  if (HasAlert(group.protocol, slot.error)) {
    std::uint32_t hardware = 0;
    const ControlItem& item = channel.model->Get(Item::kHardwareErrorStatus);
    if (ReadItem(link_, group.protocol, slot.id, item, &hardware) != BusStatus::kIoError) {
      joint.error_bits |= ErrorBitsFromHardwareStatus(static_cast<std::uint8_t>(hardware));
    }
  }
  if (slot.status == BusStatus::kServoError) ++joint.servo_errors;
}

bool DynamixelJointBus::Plausible(std::size_t joint, std::int32_t ticks) {
  ReadingCheck& check = checks_[joint];
  const ServoModel& model = *channels_[joint].model;
  const auto reachable = [&](std::int32_t from, TransportInterface::Clock::time_point since) {
    const double seconds = std::chrono::duration<double>(read_time_ - since).count();
    const double max_ticks =
        reading_speed_margin_ * model.no_load_speed_rad_s * seconds / model.radians_per_tick() +
        kReadingToleranceTicks;
    return std::abs(ticks - from) <= max_ticks;
  };
  // Two readings that agree with each other confirm a move the last accepted one rules out.
  if (!check.anchored || reachable(check.ticks, check.time) ||
      (check.has_candidate && reachable(check.candidate_ticks, check.candidate_time))) {
    check = {true, ticks, read_time_, false, 0, {}};
    return true;
  }
  check.has_candidate = true;
  check.candidate_ticks = ticks;
  check.candidate_time = read_time_;
  return false;
}

bool DynamixelJointBus::Decode(const ServoChannel& channel, const ReplySlot& slot,
                               JointFeedback* feedback, std::int32_t* ticks) const {
  const ServoModel& model = *channel.model;
  const FeedbackLayout layout = LayoutOf(model);
  const auto raw = [&](Item item) {
    const ControlItem& entry = model.Get(item);
    return ReadLe(std::span<const std::uint8_t>(slot.data).subspan(entry.address - layout.address),
                  entry.size);
  };
  const std::uint32_t position = raw(Item::kPresentPosition);
  const std::uint32_t speed = raw(Item::kPresentSpeed);
  const std::uint32_t load = raw(Item::kPresentLoad);
  const std::uint32_t voltage = raw(Item::kPresentVoltage);
  const std::uint32_t temperature = raw(Item::kPresentTemperature);
  const bool sign_magnitude = model.protocol == Protocol::kV1;
  if (position >= static_cast<std::uint32_t>(model.position_ticks) || voltage > 250 ||
      temperature > 150 || (sign_magnitude && (speed > 2047 || load > 2047))) {
    return false;
  }
  *ticks = static_cast<std::int32_t>(position);
  feedback->position_rad = channel.TicksToJoint(*ticks);
  feedback->velocity_rad_s = channel.direction * SpeedRawToRadPerSecond(model, speed);
  feedback->load = channel.direction * LoadRawToFraction(model, load);
  feedback->voltage_v = voltage * 0.1;
  feedback->temperature_c = temperature;
  return true;
}

void DynamixelJointBus::Close() {
  if (transport_->is_open() && state_ != BusState::kUnconfigured) SyncWriteTorque(false);
  transport_->Close();
  state_ = BusState::kUnconfigured;
}

}  // namespace handpick::hardware::dynamixel
