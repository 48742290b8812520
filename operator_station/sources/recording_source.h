// Replays a Leap recording (Leap v2 WebSocket JSON lines, gzip or plain): the shared real
// recordings and files written by HandRecorder. Bad lines are skipped and counted, never fatal.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "operator_station/sources/frame_pacer.h"
#include "operator_station/sources/hand_source_interface.h"
#include "operator_station/sources/leap_json_decoder.h"
#include "operator_station/sources/ndjson_line_reader.h"
#include "shared/logging/logging.h"

namespace handpick::sources {

struct RecordingSourceOptions {
  std::filesystem::path path;
  HandPreference hand_preference = HandPreference::kPreferRight;
  bool realtime = true;  // release frames at their recorded pace (false: at once)
  bool loop = false;     // restart at the end (timestamps and ids keep increasing)
};

class RecordingSource final : public HandSourceInterface {
 public:
  // Opens the recording; throws std::runtime_error saying what to do if it cannot be read.
  explicit RecordingSource(RecordingSourceOptions options);

  SourceStatus Next(hand::HandFrame* out, std::chrono::microseconds timeout) override;
  SourceHealth Health() const override { return health_; }
  std::string Describe() const override;

  // The service's gesture reports of the frame last delivered by Next().
  const LeapServiceGestures& service_gestures() const { return delivered_gestures_; }
  // timeVisible values the decoder had to estimate (see LeapJsonDecoder).
  std::uint64_t visible_time_repairs() const { return decoder_.visible_time_repairs(); }

 private:
  enum class Load { kReady, kEnd, kError };
  // Reads lines until a valid frame is pending, the file ends, or it cannot be read further.
  Load LoadPending();
  // Handles one decoded line; true when it produced a deliverable pending frame.
  bool AcceptDecoded(LeapJsonDecoder::Result result);
  bool RestartLoop();
  void Skip(const std::string& why);
  void Fail(const std::string& why);

  RecordingSourceOptions options_;
  NdjsonLineReader reader_;
  LeapJsonDecoder decoder_;
  FramePacer pacer_;
  hand::HandFrame pending_;
  LeapServiceGestures pending_gestures_;
  LeapServiceGestures delivered_gestures_;
  bool has_pending_ = false;
  bool has_previous_ = false;
  std::int64_t previous_timestamp_us_ = 0;  // source time of the last accepted frame
  std::int64_t first_timestamp_us_ = 0;     // of the current pass
  std::int64_t loop_time_offset_us_ = 0;    // added to timestamps after a loop restart
  std::int64_t loop_id_offset_ = 0;         // added to frame ids after a loop restart
  std::int64_t last_frame_id_ = 0;
  std::int64_t first_frame_id_ = 0;
  std::uint64_t frames_this_pass_ = 0;
  SourceHealth health_;
  logging::LogThrottle skip_log_throttle_{std::chrono::seconds(1)};
};

}  // namespace handpick::sources
