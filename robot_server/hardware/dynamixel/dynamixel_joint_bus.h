// JointBusInterface over a real Dynamixel bus: Protocol 1.0 and 2.0 servos may share one
// serial line. Per control cycle: one SYNC WRITE per protocol for the goals; states by BULK
// READ (1.0 MX), per-servo READ (AX-12A) and SYNC READ (2.0). When a group read loses a
// servo, the servos after it are read one by one, so one silent servo faults only its joint.
// Bring-up retries each exchange a bounded number of times (servo_bus.bring_up_retries), so a
// noisy line still comes up, and names every servo that did not. A reading that implies a
// speed beyond the servo's (servo_bus.reading_speed_margin) is discarded as corrupt unless the
// next reading confirms it. Everything the cycle needs is allocated in the constructor.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "handpick/config/servo.pb.h"
#include "robot_server/hardware/dynamixel/servo_channels.h"
#include "robot_server/hardware/dynamixel/transceiver.h"
#include "robot_server/hardware/dynamixel/transport_interface.h"
#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::hardware::dynamixel {

class DynamixelJointBus final : public JointBusInterface {
 public:
  // The bus on a SerialPort at bus.device()/bus.baud(). Throws config::ConfigError when the
  // configuration is unusable (CheckServoBusConfig).
  static std::unique_ptr<DynamixelJointBus> Create(const config::ServoBusConfig& bus);

  DynamixelJointBus(const config::ServoBusConfig& bus,
                    std::unique_ptr<TransportInterface> transport);
  ~DynamixelJointBus() override;

  BusStatus Configure() override;
  BusStatus SetTorque(bool on) override;
  BusStatus WriteGoals(const JointGoals& goals) override;
  BusStatus ReadStates(JointFeedbacks* feedback) override;
  void Close() override;
  BusState state() const override { return state_; }
  std::string_view name() const override { return transport_->name(); }
  std::string_view bring_up_failures() const override { return bring_up_failures_; }
  // Exchanges repeated during bring-up because the line garbled or lost them, since Open.
  std::uint64_t bring_up_retries_used() const { return bring_up_retries_used_; }

  // Wire time (µs) of the exchanges since the last ResetWireTime(): the bytes of every frame at
  // the baud rate plus the return delays; benchmarks compare it with the measured time.
  double wire_time_us() const { return wire_time_us_; }
  void ResetWireTime() { wire_time_us_ = 0; }

 private:
  // Servos read together (one BULK READ or SYNC READ), or one by one.
  struct ReadGroup {
    Protocol protocol = Protocol::kV1;
    bool together = false;
    std::size_t count = 0;
    std::array<std::size_t, kJointCount> joints{};
    std::array<ReplySlot, kJointCount> slots{};
  };
  // Where the feedback items sit inside one model's read block.
  struct FeedbackLayout {
    std::uint16_t address = 0;
    std::uint16_t length = 0;
  };

  // The last accepted position of one joint and a reading that contradicted it, which the
  // next reading may confirm (the arm really was moved) or not (it was corruption).
  struct ReadingCheck {
    bool anchored = false;
    std::int32_t ticks = 0;
    TransportInterface::Clock::time_point time{};
    bool has_candidate = false;
    std::int32_t candidate_ticks = 0;
    TransportInterface::Clock::time_point candidate_time{};
  };

  void BuildGroups();
  template <typename Exchange>
  BusStatus Retried(Exchange exchange);
  void NoteBringUpFailure(const ServoChannel& channel, const std::string& what);
  BusStatus IdentifyServo(const ServoChannel& channel);
  BusStatus ReadEveryJoint();
  BusStatus ConfigureServo(const ServoChannel& channel);
  BusStatus WriteIfDifferent(const ServoChannel& channel, Item item, std::uint32_t value);
  BusStatus SyncWrite(Protocol protocol, Item first, Item second,
                      const std::array<std::uint32_t, kJointCount>& first_values,
                      const std::array<std::uint32_t, kJointCount>& second_values);
  BusStatus SyncWriteTorque(bool on);
  BusStatus ReadAll();
  void ReadTogether(ReadGroup& group);
  void ReadOne(ReadGroup& group, std::size_t index);
  void Apply(const ReadGroup& group, std::size_t index);
  void CountFailure(JointFeedback& joint, BusStatus status) const;
  // Fills `feedback` and `ticks` from a reply; false when a value is impossible (undetected
  // corruption).
  bool Decode(const ServoChannel& channel, const ReplySlot& slot, JointFeedback* feedback,
              std::int32_t* ticks) const;
  // False when `ticks` is farther from the last accepted position than the servo can move
  // since then and no earlier rejected reading agrees with it.
  bool Plausible(std::size_t joint, std::int32_t ticks);
  FeedbackLayout LayoutOf(const ServoModel& model) const;
  double Track(double wire_us);

  ServoChannels channels_;
  std::uint32_t baud_;
  std::uint32_t max_consecutive_failures_;
  std::uint32_t return_delay_us_;
  std::uint32_t bring_up_retries_;
  double reading_speed_margin_;
  std::unique_ptr<TransportInterface> transport_;
  Transceiver link_;
  BusState state_ = BusState::kUnconfigured;
  std::array<ReadGroup, 3> groups_{};  // 1.0 bulk, 1.0 single, 2.0 sync
  JointFeedbacks feedback_{};
  std::array<std::int32_t, kJointCount> present_ticks_{};
  std::array<ReadingCheck, kJointCount> checks_{};
  TransportInterface::Clock::time_point read_time_{};
  std::string bring_up_failures_;
  std::uint64_t bring_up_retries_used_ = 0;
  double wire_time_us_ = 0;
};

}  // namespace handpick::hardware::dynamixel
