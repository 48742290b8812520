// The operator's per-frame hand processing: palm filter chain → workspace mapping → gestures.
// One object, built once from configuration; Process() takes a HandFrame and fills a
// fixed-size output without allocating, blocking or throwing.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "handpick/config/hand.pb.h"
#include "shared/config/config_loader.h"
#include "shared/hand/filter_chain.h"
#include "shared/hand/gesture_detector.h"
#include "shared/hand/hand_frame.h"
#include "shared/hand/workspace_mapping.h"

namespace handpick::hand {

// Frame counts since construction.
struct HandPipelineCounters {
  std::uint64_t frames = 0;          // every Process() call
  std::uint64_t hand_frames = 0;     // frames with a tracked hand
  std::uint64_t skipped_frames = 0;  // timestamp not after the previous frame's: ignored
  std::uint64_t error_frames = 0;    // hand with a non-finite palm position: ignored
  std::uint64_t hand_losses = 0;     // hand gone, replaced (new id) or silent past max_gap_ms
};

// What one frame produced.
enum class FrameStatus : std::uint8_t { kHand, kNoHand, kSkippedStale, kRejectedNotFinite };

// Readable name of a frame status, for logs.
const char* ToString(FrameStatus status);

struct HandPipelineOutput {
  std::int64_t frame_id = 0;
  std::int64_t timestamp_us = 0;
  FrameStatus status = FrameStatus::kNoHand;
  // Filtered palm (Leap frame, mm) and its target (robot base frame, m, with clamped axes);
  // empty without a hand. A refused frame keeps the last values of the current hand.
  std::optional<Eigen::Vector3d> filtered_palm_mm;
  std::optional<MappedTarget> target;
  GestureEvents events;  // gestures completed in this frame
  HandPipelineCounters counters;
};

// Issues of `config` beyond the schema's bounds, for filters, mapping and gestures.
std::vector<config::ConfigIssue> ValidateHandPipelineConfig(
    const config::HandPipelineConfig& config);

class HandPipeline {
 public:
  // Throws config::ConfigError when ValidateHandPipelineConfig finds issues (start-up only).
  explicit HandPipeline(const config::HandPipelineConfig& config);

  // Processes one frame; `out` is overwritten (its storage reused).
  void Process(const HandFrame& frame, HandPipelineOutput* out);

  const HandPipelineCounters& counters() const { return counters_; }
  const WorkspaceMapping& mapping() const { return mapping_; }

 private:
  void ProcessHand(const HandFrame& frame, const HandState& hand, HandPipelineOutput* out);
  void LoseHand();

  std::unique_ptr<FilterChain> filters_;
  WorkspaceMapping mapping_;
  GestureDetector gestures_;
  std::int64_t max_gap_us_;
  std::optional<std::int64_t> last_timestamp_us_;
  std::optional<std::int64_t> last_hand_timestamp_us_;
  std::optional<std::int32_t> hand_id_;
  std::optional<MappedTarget> target_;
  HandPipelineCounters counters_;
};

}  // namespace handpick::hand
