// Bring-up order of DynamixelJointBus on a gmock transport: open → per servo ping, model
// check, torque off, return delay and limits → (torque request) read states, hold goals,
// torque on → close with torque off. The replies come from an in-process VirtualServoBus.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "robot_server/hardware/dynamixel/dynamixel_joint_bus.h"
#include "robot_server/hardware/dynamixel/packet_codec.h"
#include "robot_server/tools/virtual_bus/virtual_servo_bus.h"
#include "tests/robot_server/hardware/dynamixel/bus_test_support.h"

namespace handpick::hardware::dynamixel {
namespace {

using ::testing::_;
using ::testing::AnyNumber;
using ::testing::Invoke;
using ::testing::Return;

class MockTransport : public TransportInterface {
 public:
  MOCK_METHOD(IoStatus, Open, (), (override));
  MOCK_METHOD(void, Close, (), (override));
  MOCK_METHOD(bool, is_open, (), (const, override));
  MOCK_METHOD(IoStatus, Write, (std::span<const std::uint8_t>), (override));
  MOCK_METHOD(IoStatus, Read, (std::span<std::uint8_t>, Clock::time_point, std::size_t*),
              (override));
  MOCK_METHOD(void, DiscardInput, (), (override));
  MOCK_METHOD(std::uint32_t, baud, (), (const, override));
  MOCK_METHOD(std::string_view, name, (), (const, override));
  MOCK_METHOD(std::string_view, last_error, (), (const, override));
};

// Decodes a written frame; for matching and for the emulated servos.
Packet DecodeInstruction(std::span<const std::uint8_t> bytes) {
  Packet packet;
  ParseFrame(bytes, PacketKind::kInstruction, ProtocolFilter::kBoth, &packet);
  return packet;
}

MATCHER_P3(IsFrame, instruction, id, address, "") {
  const Packet packet = DecodeInstruction(arg);
  const bool address_matches =
      address < 0 || (packet.param_count > 0 && packet.params[0] == address);
  return packet.instruction == instruction && packet.id == id && address_matches;
}

class BringUpTest : public ::testing::Test {
 protected:
  BringUpTest() : servos_(DefaultChain()) {
    auto transport = std::make_unique<MockTransport>();
    mock_ = transport.get();
    ON_CALL(*mock_, is_open()).WillByDefault(Invoke([this] { return open_; }));
    ON_CALL(*mock_, baud()).WillByDefault(Return(1000000));
    ON_CALL(*mock_, name()).WillByDefault(Return("mock"));
    EXPECT_CALL(*mock_, is_open()).Times(AnyNumber());
    EXPECT_CALL(*mock_, baud()).Times(AnyNumber());
    EXPECT_CALL(*mock_, name()).Times(AnyNumber());
    EXPECT_CALL(*mock_, DiscardInput()).Times(AnyNumber());
    EXPECT_CALL(*mock_, Read(_, _, _))
        .Times(AnyNumber())
        .WillRepeatedly(Invoke(
            [this](std::span<std::uint8_t> out, auto, std::size_t* n) { return Deliver(out, n); }));
    bus_ =
        std::make_unique<DynamixelJointBus>(testing::TestBusConfig("mock"), std::move(transport));
  }

  IoStatus Respond(std::span<const std::uint8_t> frame) {
    ReplyPlan plan;
    servos_.Handle(DecodeInstruction(frame), &plan);
    for (std::size_t i = 0; i < plan.count; ++i) {
      pending_.insert(pending_.end(), plan.replies[i].frame.begin(),
                      plan.replies[i].frame.begin() + plan.replies[i].size);
    }
    return IoStatus::kOk;
  }

  IoStatus Deliver(std::span<std::uint8_t> out, std::size_t* n) {
    *n = std::min(out.size(), pending_.size());
    if (*n == 0) return IoStatus::kTimeout;
    std::copy_n(pending_.begin(), *n, out.begin());
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(*n));
    return IoStatus::kOk;
  }

  void ExpectWrite(std::uint8_t instruction, std::uint8_t id, int address = -1) {
    EXPECT_CALL(*mock_, Write(IsFrame(instruction, id, address)))
        .WillOnce(Invoke([this](std::span<const std::uint8_t> f) { return Respond(f); }));
  }

  VirtualServoBus servos_;
  std::vector<std::uint8_t> pending_;
  MockTransport* mock_ = nullptr;
  bool open_ = false;
  std::unique_ptr<DynamixelJointBus> bus_;
};

TEST_F(BringUpTest, OpenPingConfigureTorqueCloseInOrder) {
  // Configure's defensive Close() and the destructor's; the ordered one below is the last.
  EXPECT_CALL(*mock_, Close()).Times(AnyNumber());
  {
    ::testing::InSequence order;
    EXPECT_CALL(*mock_, Open()).WillOnce(Invoke([this] {
      open_ = true;
      return IoStatus::kOk;
    }));
    for (std::uint8_t id = 1; id <= 4; ++id) {
      ExpectWrite(kPing, id);
      ExpectWrite(kRead, id, 0);    // model number and firmware
      ExpectWrite(kWrite, id, 24);  // torque off before any EEPROM write
      ExpectWrite(kRead, id, 5);    // return delay: factory 250 differs from 10
      ExpectWrite(kWrite, id, 5);
      ExpectWrite(kRead, id, 6);  // CW limit already 0: no write
      ExpectWrite(kRead, id, 8);  // CCW limit already the full range: no write
    }
    ExpectWrite(kBulkRead, kBroadcastId);       // present state of the MX servos
    ExpectWrite(kRead, 4, 36);                  // the AX-12A cannot bulk read
    ExpectWrite(kSyncWrite, kBroadcastId, 30);  // goal = present before torque
    ExpectWrite(kSyncWrite, kBroadcastId, 24);  // torque on
    ExpectWrite(kSyncWrite, kBroadcastId, 24);  // torque off at close
    EXPECT_CALL(*mock_, Close()).WillOnce(Invoke([this] { open_ = false; })).RetiresOnSaturation();
  }
  ASSERT_EQ(bus_->Configure(), BusStatus::kOk);
  EXPECT_EQ(bus_->state(), BusState::kConfigured);
  ASSERT_EQ(bus_->SetTorque(true), BusStatus::kOk);
  EXPECT_EQ(servos_.Find(1)->Get(Item::kTorqueEnable), 1u);
  EXPECT_EQ(servos_.Find(4)->return_delay_us(), 20u);
  bus_->Close();
  EXPECT_EQ(bus_->state(), BusState::kUnconfigured);
  EXPECT_EQ(servos_.Find(4)->Get(Item::kTorqueEnable), 0u);
}

TEST_F(BringUpTest, OpenFailureIsAnIoErrorAndNoServoIsTouched) {
  EXPECT_CALL(*mock_, Open()).WillOnce(Return(IoStatus::kError));
  EXPECT_CALL(*mock_, last_error()).WillRepeatedly(Return("cannot open serial port on mock"));
  EXPECT_CALL(*mock_, Write(_)).Times(0);
  EXPECT_CALL(*mock_, Close()).Times(AnyNumber());
  EXPECT_EQ(bus_->Configure(), BusStatus::kIoError);
  EXPECT_EQ(bus_->state(), BusState::kUnconfigured);
}

TEST_F(BringUpTest, CallsOutOfLifecycleOrderAreRefused) {
  EXPECT_CALL(*mock_, Write(_)).Times(0);
  EXPECT_CALL(*mock_, Close()).Times(AnyNumber());
  JointFeedbacks feedback;
  EXPECT_EQ(bus_->SetTorque(true), BusStatus::kWrongState);
  EXPECT_EQ(bus_->WriteGoals({}), BusStatus::kWrongState);
  EXPECT_EQ(bus_->ReadStates(&feedback), BusStatus::kWrongState);
}

}  // namespace
}  // namespace handpick::hardware::dynamixel
