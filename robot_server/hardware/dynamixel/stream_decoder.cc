#include "robot_server/hardware/dynamixel/stream_decoder.h"

#include <algorithm>
#include <cstring>

namespace handpick::hardware::dynamixel {

void StreamDecoder::Compact() {
  if (begin_ == 0) return;
  std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  begin_ = 0;
}

void StreamDecoder::Feed(std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    Compact();
    if (end_ == buffer_.size()) {
      // Full without a frame: the oldest half can never start an acceptable frame.
      begin_ = buffer_.size() / 2;
      skipped_bytes_ += begin_;
      Compact();
    }
    const std::size_t n = std::min(bytes.size(), buffer_.size() - end_);
    std::memcpy(buffer_.data() + end_, bytes.data(), n);
    end_ += n;
    bytes = bytes.subspan(n);
  }
}

DecodeEvent StreamDecoder::Next(Packet* out) {
  while (begin_ < end_) {
    const std::span<const std::uint8_t> pending(buffer_.data() + begin_, end_ - begin_);
    const FrameResult result = ParseFrame(pending, kind_, filter_, out);
    begin_ += result.consumed;
    switch (result.outcome) {
      case FrameOutcome::kPacket:
        return DecodeEvent::kPacket;
      case FrameOutcome::kNeedMore:
        return DecodeEvent::kNeedMore;
      case FrameOutcome::kSkip:
        skipped_bytes_ += result.consumed;
        break;
      case FrameOutcome::kBadChecksum:
      case FrameOutcome::kBadLength:
        return DecodeEvent::kCorrupt;
    }
  }
  return DecodeEvent::kNeedMore;
}

void StreamDecoder::Reset() {
  begin_ = 0;
  end_ = 0;
}

}  // namespace handpick::hardware::dynamixel
