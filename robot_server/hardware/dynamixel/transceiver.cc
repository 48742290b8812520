#include "robot_server/hardware/dynamixel/transceiver.h"

#include <algorithm>

#include "robot_server/hardware/dynamixel/packet_codec.h"

namespace handpick::hardware::dynamixel {
namespace {

using Clock = TransportInterface::Clock;

bool Unanswered(const ReplySlot& slot) { return slot.status == BusStatus::kTimeout; }

}  // namespace

Transceiver::Transceiver(TransportInterface* transport, LinkTiming timing)
    : transport_(transport), timing_(timing), decoder_(PacketKind::kStatus, ProtocolFilter::kV1) {}

BusStatus Transceiver::Transmit(const Packet& request, std::size_t* frame_bytes) {
  *frame_bytes = EncodeFrame(request, PacketKind::kInstruction, frame_);
  if (*frame_bytes == 0) return BusStatus::kInvalidArgument;
  transport_->DiscardInput();  // late bytes of an earlier timed-out exchange
  decoder_.Reset();
  decoder_.set_filter(FilterFor(request.protocol));
  if (transport_->Write({frame_.data(), *frame_bytes}) != IoStatus::kOk) {
    return BusStatus::kIoError;
  }
  return timing_.discard_echo ? SkipEcho(*frame_bytes) : BusStatus::kOk;
}

BusStatus Transceiver::SkipEcho(std::size_t frame_bytes) {
  const auto deadline =
      Clock::now() + std::chrono::microseconds(
                         static_cast<std::int64_t>(WireTimeUs(frame_bytes, transport_->baud())) +
                         timing_.margin_us);
  std::array<std::uint8_t, kMaxFrameBytes> echo{};
  std::size_t have = 0;
  while (have < frame_bytes) {
    std::size_t n = 0;
    const IoStatus io = transport_->Read({echo.data() + have, frame_bytes - have}, deadline, &n);
    if (io == IoStatus::kError) return BusStatus::kIoError;
    if (io == IoStatus::kTimeout) return BusStatus::kTimeout;
    have += n;
  }
  return std::equal(echo.begin(), echo.begin() + frame_bytes, frame_.begin()) ? BusStatus::kOk
                                                                              : BusStatus::kCorrupt;
}

BusStatus Transceiver::Send(const Packet& request) {
  std::size_t frame_bytes = 0;
  const BusStatus status = Transmit(request, &frame_bytes);
  last_wire_time_us_ = WireTimeUs(frame_bytes, transport_->baud());
  return status;
}

BusStatus Transceiver::Exchange(const Packet& request, std::span<ReplySlot> slots) {
  for (ReplySlot& slot : slots) {
    slot.status = BusStatus::kTimeout;
    slot.error = 0;
  }
  std::size_t frame_bytes = 0;
  const auto start = Clock::now();
  const BusStatus sent = Transmit(request, &frame_bytes);
  if (sent != BusStatus::kOk) {
    for (ReplySlot& slot : slots) slot.status = sent;
    return sent;
  }
  double wire_us = WireTimeUs(frame_bytes, transport_->baud());
  double stuffing_us = 0;  // worst-case 2.0 stuffing: in the deadline, not in the wire time
  for (const ReplySlot& slot : slots) {
    wire_us +=
        timing_.return_delay_us +
        WireTimeUs(StatusFrameBytes(request.protocol, slot.expected_bytes), transport_->baud());
    if (request.protocol == Protocol::kV2) {
      stuffing_us += WireTimeUs(slot.expected_bytes / 3, transport_->baud());
    }
  }
  last_wire_time_us_ = wire_us;
  const auto deadline = start + std::chrono::microseconds(static_cast<std::int64_t>(
                                    wire_us + stuffing_us + timing_.margin_us));
  return Collect(slots, deadline);
}

BusStatus Transceiver::Transact(const Packet& request, ReplySlot* slot) {
  return Exchange(request, {slot, 1});
}

void Transceiver::Accept(const Packet& packet, std::span<ReplySlot> slots) {
  auto match = std::find_if(slots.begin(), slots.end(), [&](const ReplySlot& slot) {
    return slot.id == packet.id && slot.status != BusStatus::kOk &&
           slot.status != BusStatus::kServoError && packet.param_count == slot.expected_bytes;
  });
  if (match == slots.end()) {
    // A reply nobody asked for (wrong id or size) spoils the reply expected next.
    auto next = std::find_if(slots.begin(), slots.end(), Unanswered);
    if (next != slots.end()) next->status = BusStatus::kCorrupt;
    ++corrupt_frames_;
    return;
  }
  std::copy_n(packet.params.begin(), packet.param_count, match->data.begin());
  match->error = packet.error;
  match->status = packet.error != 0 ? BusStatus::kServoError : BusStatus::kOk;
}

BusStatus Transceiver::Collect(std::span<ReplySlot> slots, Clock::time_point deadline) {
  while (std::any_of(slots.begin(), slots.end(), Unanswered)) {
    const DecodeEvent event = decoder_.Next(&packet_);
    if (event == DecodeEvent::kPacket) {
      Accept(packet_, slots);
      continue;
    }
    if (event == DecodeEvent::kCorrupt) {
      ++corrupt_frames_;
      auto next = std::find_if(slots.begin(), slots.end(), Unanswered);
      if (next != slots.end()) next->status = BusStatus::kCorrupt;
      continue;
    }
    std::size_t received = 0;
    const IoStatus io = transport_->Read(receive_, deadline, &received);
    if (io == IoStatus::kTimeout) break;
    if (io == IoStatus::kError) return BusStatus::kIoError;
    decoder_.Feed({receive_.data(), received});
  }
  for (const ReplySlot& slot : slots) {
    if (slot.status != BusStatus::kOk) return slot.status;
  }
  return BusStatus::kOk;
}

}  // namespace handpick::hardware::dynamixel
