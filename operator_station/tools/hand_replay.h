// Running the hand pipeline over a whole source as fast as it can go, for handpick-hand and
// the evaluation: per-frame outputs, their JSON form, and the run's summary counts.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "operator_station/sources/hand_source_interface.h"
#include "shared/hand/hand_pipeline.h"

namespace handpick::tools {

// What one run produced, counted over every frame.
struct ReplaySummary {
  std::string file;  // the recording's path, or "scripted"
  std::uint64_t frames = 0;
  std::uint64_t hand_frames = 0;
  std::uint64_t taps = 0;
  std::uint64_t double_taps = 0;
  // Input records dropped: the source's malformed or out-of-order lines plus frames the
  // pipeline skipped for a timestamp not after the previous one.
  std::uint64_t skipped = 0;
  // Failures: source errors other than skips (a read error) plus frames the pipeline rejected
  // for a non-finite palm.
  std::uint64_t errors = 0;
  bool read_failed = false;  // the source stopped with an error before its end
  std::string last_error;    // the source's last error, if any
};

// Adds one output's frame and gesture counts to `summary`.
void Tally(const hand::HandPipelineOutput& out, ReplaySummary* summary);

// Runs `pipeline` over `source` until it ends or fails, calling `on_frame` (may be empty) for
// every output; the summary's source counts come from the source's health at the end.
ReplaySummary Replay(sources::HandSourceInterface& source, hand::HandPipeline& pipeline,
                     const std::function<void(const hand::HandPipelineOutput&)>& on_frame);

// The outputs of a fresh pipeline built from `config` over `frames`, one per frame.
std::vector<hand::HandPipelineOutput> RunPipeline(const config::HandPipelineConfig& config,
                                                  std::span<const hand::HandFrame> frames);

// One frame as printed by handpick-hand: t_us, frame_id, hand, palm [x,y,z] mm or null,
// target [x,y,z] m or null, clamped, events (gesture names).
nlohmann::json FrameJson(const hand::HandPipelineOutput& out);

// The summary line: summary true, file, frames, hand_frames, taps, double_taps, skipped,
// errors (and error when the source failed).
nlohmann::json SummaryJson(const ReplaySummary& summary);

}  // namespace handpick::tools
