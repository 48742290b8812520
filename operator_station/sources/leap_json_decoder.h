// Decodes one line of a Leap v2 WebSocket recording (protocol version 6 JSON) into a
// HandFrame and the service's gesture reports. Parsing allocates (it is the I/O edge); the
// outputs are fixed-size.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "operator_station/sources/hand_selection.h"
#include "operator_station/sources/leap_service_gestures.h"
#include "shared/hand/hand_frame.h"

namespace handpick::sources {

class LeapJsonDecoder {
 public:
  enum class Result {
    kFrame,        // a tracking frame was decoded into the outputs
    kHeader,       // a version header; nothing to deliver
    kMalformed,    // the line is refused: error() says why
    kUnsupported,  // a header of a protocol version this decoder does not read
  };
  // The WebSocket protocol version whose frame shape this decoder reads.
  static constexpr int kProtocolVersion = 6;
  // metadata.generatedBy of files written by handpick's recorder (their timeVisible is exact).
  static constexpr std::string_view kRecorderName = "handpick-recorder";

  explicit LeapJsonDecoder(HandPreference preference) : preference_(preference) {}

  // Decodes `line`. On kFrame, `frame` (ids, timestamp, the operator's hand or none) and
  // `gestures` are overwritten; receive_time_us is left to the caller.
  Result Decode(std::string_view line, hand::HandFrame* frame, LeapServiceGestures* gestures);
  // The same for a line already parsed into a JSON object (a WebSocket message whose other
  // keys the caller reads first).
  Result DecodeParsed(const nlohmann::json& parsed, hand::HandFrame* frame,
                      LeapServiceGestures* gestures);

  // Forgets per-hand history (a recording restarts).
  void Reset();

  // Why the last line was refused (no file or line number: the caller adds them).
  const std::string& error() const { return error_; }
  // How many timeVisible values were replaced by an estimate (see Decode's .cc).
  std::uint64_t visible_time_repairs() const { return visible_time_repairs_; }

 private:
  // The last trustworthy timeVisible of one hand id.
  struct VisibleTimeMemory {
    std::int32_t hand_id = -1;
    std::int64_t first_seen_us = 0;  // frame timestamp when this id first appeared
    std::int64_t last_good_us = -1;  // last trustworthy visible time, -1 if none
    std::int64_t last_good_at_us = 0;
  };

  Result DecodeHeader(const nlohmann::json& header);
  bool DecodeFrame(const nlohmann::json& json, hand::HandFrame* frame);
  bool DecodeHand(const nlohmann::json& json, std::int64_t timestamp_us, hand::HandState* out);
  bool DecodeFingers(const nlohmann::json& pointables, hand::HandState* out);
  bool DecodeGestures(const nlohmann::json& json, LeapServiceGestures* out);
  std::int64_t VisibleTimeUs(std::int32_t hand_id, double reported_s, std::int64_t timestamp_us);
  VisibleTimeMemory& MemoryFor(std::int32_t hand_id, std::int64_t timestamp_us);

  HandPreference preference_;
  bool repair_visible_time_ = true;  // off for files written by handpick's own recorder
  std::array<VisibleTimeMemory, 4> memory_{};
  std::size_t next_memory_slot_ = 0;
  std::uint64_t visible_time_repairs_ = 0;
  std::string error_;
};

}  // namespace handpick::sources
