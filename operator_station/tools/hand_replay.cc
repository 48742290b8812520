#include "operator_station/tools/hand_replay.h"

namespace handpick::tools {
namespace {

nlohmann::json VectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

void Tally(const hand::HandPipelineOutput& out, ReplaySummary* summary) {
  ++summary->frames;
  if (out.status == hand::FrameStatus::kHand) ++summary->hand_frames;
  if (out.status == hand::FrameStatus::kSkippedStale) ++summary->skipped;
  if (out.status == hand::FrameStatus::kRejectedNotFinite) ++summary->errors;
  for (const hand::GestureEvent& event : out.events) {
    if (event.type == hand::GestureType::kTap) ++summary->taps;
    if (event.type == hand::GestureType::kDoubleTap) ++summary->double_taps;
  }
}

ReplaySummary Replay(sources::HandSourceInterface& source, hand::HandPipeline& pipeline,
                     const std::function<void(const hand::HandPipelineOutput&)>& on_frame) {
  ReplaySummary summary;
  hand::HandFrame frame;
  hand::HandPipelineOutput out;
  sources::SourceStatus status;
  while ((status = source.Next(&frame, std::chrono::microseconds(0))) !=
             sources::SourceStatus::kEnd &&
         status != sources::SourceStatus::kError) {
    if (status != sources::SourceStatus::kFrame) continue;
    pipeline.Process(frame, &out);
    Tally(out, &summary);
    if (on_frame) on_frame(out);
  }
  const sources::SourceHealth health = source.Health();
  summary.skipped += health.frames_skipped;
  summary.errors += health.errors - std::min(health.errors, health.frames_skipped);
  summary.read_failed = status == sources::SourceStatus::kError;
  summary.last_error = health.last_error;
  return summary;
}

std::vector<hand::HandPipelineOutput> RunPipeline(const config::HandPipelineConfig& config,
                                                  std::span<const hand::HandFrame> frames) {
  hand::HandPipeline pipeline(config);
  std::vector<hand::HandPipelineOutput> outputs(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) pipeline.Process(frames[i], &outputs[i]);
  return outputs;
}

nlohmann::json FrameJson(const hand::HandPipelineOutput& out) {
  nlohmann::json line;
  line["t_us"] = out.timestamp_us;
  line["frame_id"] = out.frame_id;
  // A skipped or rejected frame keeps the pipeline's last values; print them only for a hand.
  const bool hand = out.status == hand::FrameStatus::kHand;
  line["hand"] = hand;
  line["palm"] = hand && out.filtered_palm_mm ? VectorJson(*out.filtered_palm_mm) : nullptr;
  line["target"] = hand && out.target ? VectorJson(out.target->position_m) : nullptr;
  line["clamped"] = hand && out.target && out.target->clamped.any();
  nlohmann::json events = nlohmann::json::array();
  for (const hand::GestureEvent& event : out.events) events.push_back(hand::ToString(event.type));
  line["events"] = std::move(events);
  return line;
}

nlohmann::json SummaryJson(const ReplaySummary& summary) {
  nlohmann::json line;
  line["summary"] = true;
  line["file"] = summary.file;
  line["frames"] = summary.frames;
  line["hand_frames"] = summary.hand_frames;
  line["taps"] = summary.taps;
  line["double_taps"] = summary.double_taps;
  line["skipped"] = summary.skipped;
  line["errors"] = summary.errors;
  if (summary.read_failed) line["error"] = summary.last_error;
  return line;
}

}  // namespace handpick::tools
