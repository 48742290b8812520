// Request/reply exchanges on a Dynamixel bus: sends one instruction frame and collects the
// status replies of one or more servos within a deadline computed from the frame sizes, the
// baud rate, the servos' return delay and a margin. No allocation; errors are BusStatus values.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "robot_server/hardware/dynamixel/protocol.h"
#include "robot_server/hardware/dynamixel/stream_decoder.h"
#include "robot_server/hardware/dynamixel/transport_interface.h"
#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::hardware::dynamixel {

inline constexpr std::size_t kMaxReplyData = 64;

// One expected reply: filled in by Exchange().
struct ReplySlot {
  std::uint8_t id = 0;
  std::uint16_t expected_bytes = 0;        // data bytes the reply must carry
  BusStatus status = BusStatus::kTimeout;  // kOk, kServoError (error != 0), kTimeout, kCorrupt
  std::uint8_t error = 0;                  // the status packet's error byte
  std::array<std::uint8_t, kMaxReplyData> data{};
};

struct LinkTiming {
  std::uint32_t return_delay_us = 0;  // servos' return delay time
  std::uint32_t margin_us = 3000;     // added once per exchange: USB latency, scheduling
  bool discard_echo = false;          // the adapter echoes what we send (half-duplex wiring)
};

// Time for `bytes` on the wire at `baud` (10 bits per byte: start, 8 data, stop), µs.
constexpr double WireTimeUs(std::size_t bytes, std::uint32_t baud) {
  return static_cast<double>(bytes) * 10.0 * 1e6 / baud;
}
// Size of a status frame carrying `data_bytes` (without 2.0 stuffing).
constexpr std::size_t StatusFrameBytes(Protocol protocol, std::size_t data_bytes) {
  return (protocol == Protocol::kV1 ? 6 : 11) + data_bytes;
}

class Transceiver {
 public:
  Transceiver(TransportInterface* transport, LinkTiming timing);

  // Sends one instruction that has no reply (SYNC WRITE, broadcast).
  BusStatus Send(const Packet& request);
  // Sends `request`, then collects one reply per slot (in slot order on the wire).
  // Returns kOk when every slot is kOk, else the first slot's failure.
  BusStatus Exchange(const Packet& request, std::span<ReplySlot> slots);
  // Exchange with a single reply.
  BusStatus Transact(const Packet& request, ReplySlot* slot);

  void set_timing(const LinkTiming& timing) { timing_ = timing; }
  const LinkTiming& timing() const { return timing_; }
  TransportInterface& transport() { return *transport_; }
  // Wire time of the last exchange: request + replies + return delays, µs (for benchmarks).
  double last_wire_time_us() const { return last_wire_time_us_; }
  std::uint64_t corrupt_frames() const { return corrupt_frames_; }

 private:
  BusStatus Transmit(const Packet& request, std::size_t* frame_bytes);
  BusStatus SkipEcho(std::size_t frame_bytes);
  BusStatus Collect(std::span<ReplySlot> slots, TransportInterface::Clock::time_point deadline);
  void Accept(const Packet& packet, std::span<ReplySlot> slots);

  TransportInterface* transport_;
  LinkTiming timing_;
  StreamDecoder decoder_;
  Packet packet_;
  std::array<std::uint8_t, kMaxFrameBytes> frame_{};
  std::array<std::uint8_t, 256> receive_{};
  double last_wire_time_us_ = 0;
  std::uint64_t corrupt_frames_ = 0;
};

}  // namespace handpick::hardware::dynamixel
