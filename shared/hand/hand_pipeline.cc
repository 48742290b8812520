#include "shared/hand/hand_pipeline.h"

#include <cmath>

#include "shared/hand/filter_chain_config.h"

namespace handpick::hand {
namespace {

// Validates before any member is built, so a bad config fails with every issue listed.
const config::HandPipelineConfig& Validated(const config::HandPipelineConfig& config) {
  auto issues = ValidateHandPipelineConfig(config);
  if (!issues.empty()) throw config::ConfigError(std::move(issues));
  return config;
}

}  // namespace

const char* ToString(FrameStatus status) {
  switch (status) {
    case FrameStatus::kHand:
      return "hand";
    case FrameStatus::kNoHand:
      return "no hand";
    case FrameStatus::kSkippedStale:
      return "skipped: timestamp not after the previous frame";
    case FrameStatus::kRejectedNotFinite:
      return "rejected: non-finite palm position";
  }
  return "unknown";
}

std::vector<config::ConfigIssue> ValidateHandPipelineConfig(
    const config::HandPipelineConfig& config) {
  std::vector<config::ConfigIssue> issues =
      ValidateFilterChainConfig(config.filters(), "hand.filters");
  for (auto& issue : ValidateMappingConfig(config.mapping(), "hand.mapping")) {
    issues.push_back(std::move(issue));
  }
  for (auto& issue : ValidateGestureConfig(config.gestures(), "hand.gestures")) {
    issues.push_back(std::move(issue));
  }
  return issues;
}

HandPipeline::HandPipeline(const config::HandPipelineConfig& config)
    : filters_(MakeFilterChain(Validated(config).filters())),
      mapping_(config.mapping()),
      gestures_(ToParams(config.gestures())),
      max_gap_us_(static_cast<std::int64_t>(std::llround(config.filters().max_gap_ms() * 1e3))) {}

void HandPipeline::Process(const HandFrame& frame, HandPipelineOutput* out) {
  ++counters_.frames;
  out->frame_id = frame.frame_id;
  out->timestamp_us = frame.timestamp_us;
  out->events.Clear();
  if (last_timestamp_us_ && frame.timestamp_us <= *last_timestamp_us_) {
    ++counters_.skipped_frames;
    out->status = FrameStatus::kSkippedStale;
  } else {
    last_timestamp_us_ = frame.timestamp_us;
    if (frame.hand) {
      ++counters_.hand_frames;
      ProcessHand(frame, *frame.hand, out);
    } else {
      if (hand_id_) LoseHand();
      out->status = FrameStatus::kNoHand;
    }
  }
  out->filtered_palm_mm = filters_->output();
  out->target = target_;
  out->counters = counters_;
}

void HandPipeline::ProcessHand(const HandFrame& frame, const HandState& hand,
                               HandPipelineOutput* out) {
  const bool replaced = hand_id_ && *hand_id_ != hand.id;
  const bool silent =
      last_hand_timestamp_us_ && frame.timestamp_us - *last_hand_timestamp_us_ > max_gap_us_;
  if (hand_id_ && (replaced || silent)) LoseHand();
  const FilterResult filtered = filters_->Filter(frame.timestamp_us, hand.palm_position_mm);
  if (filtered.status != SampleStatus::kAccepted) {
    ++counters_.error_frames;
    out->status = FrameStatus::kRejectedNotFinite;
    return;
  }
  hand_id_ = hand.id;
  last_hand_timestamp_us_ = frame.timestamp_us;
  target_ = mapping_.Map(*filtered.position_mm);
  gestures_.Update(frame.timestamp_us, hand, &out->events);
  out->status = FrameStatus::kHand;
}

void HandPipeline::LoseHand() {
  ++counters_.hand_losses;
  filters_->Reset();
  gestures_.HandLost();
  hand_id_.reset();
  last_hand_timestamp_us_.reset();
  target_.reset();
}

}  // namespace handpick::hand
