// Replays the hand frames of an MCAP recording made by `handpick-monitor record` (channel
// "/<robot>/hand_frame", handpick.telemetry.HandFrameSample) as a hand source, so
// `operator_station --source FILE.mcap` re-runs a recorded hand session. The first robot's
// hand frames are used; a file cut short replays every complete message.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "handpick/telemetry/operator.pb.h"
#include "operator_station/sources/frame_pacer.h"
#include "operator_station/sources/hand_source_interface.h"
#include "shared/mcap/mcap_reader.h"

namespace handpick::sources {

struct McapSourceOptions {
  std::filesystem::path path;
  hand::HandSide side = hand::HandSide::kRight;  // the recording does not carry the side
  bool realtime = true;  // release frames at their recorded pace (false: at once)
  bool loop = false;     // restart at the end (timestamps and ids keep increasing)
};

class McapSource final : public HandSourceInterface {
 public:
  // Reads the file; throws std::runtime_error when it cannot be read or holds no hand frames.
  explicit McapSource(McapSourceOptions options);

  SourceStatus Next(hand::HandFrame* out, std::chrono::microseconds timeout) override;
  SourceHealth Health() const override { return health_; }
  std::string Describe() const override;

 private:
  // Advances to the next hand frame of the chosen channel; false at the end of the file.
  bool LoadPending();
  bool RestartLoop();
  void ToHandFrame(const telemetry::HandFrameSample& sample, hand::HandFrame* out);

  McapSourceOptions options_;
  std::string file_bytes_;  // the whole recording, re-read on each loop pass
  std::optional<mcap::McapReader> reader_;
  std::string channel_;  // "/<robot>/hand_frame" of the first robot seen
  FramePacer pacer_;
  telemetry::HandFrameSample pending_;
  bool has_pending_ = false;
  std::int64_t pending_time_us_ = 0;  // pending_'s source time with the loop offset
  std::int64_t first_time_us_ = 0;
  std::int64_t last_time_us_ = 0;
  std::int64_t time_offset_us_ = 0;
  std::int64_t id_offset_ = 0;
  std::int64_t first_id_ = 0;
  std::int64_t last_id_ = 0;
  std::uint64_t frames_this_pass_ = 0;
  std::optional<hand::HandState> previous_hand_;  // for the palm velocity estimate
  std::int64_t previous_time_us_ = 0;
  std::int32_t hand_id_ = 0;
  std::int64_t hand_since_us_ = 0;
  SourceHealth health_;
};

}  // namespace handpick::sources
