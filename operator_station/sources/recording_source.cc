#include "operator_station/sources/recording_source.h"

#include <stdexcept>
#include <string_view>

#include "shared/logging/logging.h"

namespace handpick::sources {
namespace {

std::shared_ptr<spdlog::logger> Log() { return logging::Get("sources.recording"); }

}  // namespace

RecordingSource::RecordingSource(RecordingSourceOptions options)
    : options_(std::move(options)), decoder_(options_.hand_preference), pacer_(options_.realtime) {
  if (!reader_.Open(options_.path)) {
    throw std::runtime_error(
        "hand recording " + reader_.error() +
        " (give a .ndjson.gz or .ndjson Leap recording as hand.source.source)");
  }
  health_.connected = true;
}

std::string RecordingSource::Describe() const {
  return "recording " + options_.path.string() + (options_.realtime ? " (realtime" : " (fast") +
         (options_.loop ? ", loop)" : ")");
}

SourceStatus RecordingSource::Next(hand::HandFrame* out, std::chrono::microseconds timeout) {
  if (health_.state == SourceState::kEnded) return SourceStatus::kEnd;
  if (health_.state == SourceState::kFailed) return SourceStatus::kError;
  if (!has_pending_) {
    const Load load = LoadPending();
    if (load == Load::kEnd) {
      health_.state = SourceState::kEnded;
      return SourceStatus::kEnd;
    }
    if (load == Load::kError) return SourceStatus::kError;
  }
  if (!pacer_.WaitUntilDue(pending_.timestamp_us, timeout)) return SourceStatus::kNoFrame;
  *out = pending_;
  out->receive_time_us = SteadyNowUs();
  delivered_gestures_ = pending_gestures_;
  has_pending_ = false;
  health_.state = SourceState::kStreaming;
  ++health_.frames_delivered;
  return SourceStatus::kFrame;
}

RecordingSource::Load RecordingSource::LoadPending() {
  while (true) {
    std::string_view line;
    switch (reader_.ReadLine(&line)) {
      case NdjsonLineReader::Status::kLine:
        if (AcceptDecoded(decoder_.Decode(line, &pending_, &pending_gestures_))) {
          return Load::kReady;
        }
        if (health_.state == SourceState::kFailed) return Load::kError;
        break;
      case NdjsonLineReader::Status::kOverlong:
        Skip("line longer than 4 MiB");
        break;
      case NdjsonLineReader::Status::kEnd:
        if (!options_.loop || frames_this_pass_ == 0 || !RestartLoop()) return Load::kEnd;
        break;
      case NdjsonLineReader::Status::kError:
        Fail(reader_.error());
        return Load::kError;
    }
  }
}

bool RecordingSource::AcceptDecoded(LeapJsonDecoder::Result result) {
  if (result == LeapJsonDecoder::Result::kHeader) return false;
  if (result == LeapJsonDecoder::Result::kUnsupported) {
    Fail(options_.path.string() + ":" + std::to_string(reader_.line_number()) + ": " +
         decoder_.error());
    return false;
  }
  if (result == LeapJsonDecoder::Result::kMalformed) {
    Skip(decoder_.error());
    return false;
  }
  if (frames_this_pass_ == 0) {
    first_timestamp_us_ = pending_.timestamp_us;
    first_frame_id_ = pending_.frame_id;
  }
  const std::int64_t raw_timestamp_us = pending_.timestamp_us;
  pending_.timestamp_us += loop_time_offset_us_;
  if (has_previous_ && pending_.timestamp_us <= previous_timestamp_us_) {
    Skip("timestamp " + std::to_string(raw_timestamp_us) +
         " µs is not after the previous frame's; frame dropped");
    return false;
  }
  last_frame_id_ = pending_.frame_id;
  pending_.frame_id += loop_id_offset_;
  previous_timestamp_us_ = pending_.timestamp_us;
  has_previous_ = true;
  ++frames_this_pass_;
  has_pending_ = true;
  return true;
}

bool RecordingSource::RestartLoop() {
  const std::int64_t span_us = previous_timestamp_us_ - loop_time_offset_us_ - first_timestamp_us_;
  const std::int64_t period_us =
      frames_this_pass_ > 1 ? span_us / static_cast<std::int64_t>(frames_this_pass_ - 1) : 1;
  loop_time_offset_us_ += span_us + std::max<std::int64_t>(period_us, 1);
  loop_id_offset_ += last_frame_id_ - first_frame_id_ + 1;
  frames_this_pass_ = 0;
  decoder_.Reset();
  if (!reader_.Rewind()) {
    Fail(reader_.error());
    return false;
  }
  return true;
}

void RecordingSource::Skip(const std::string& why) {
  ++health_.frames_skipped;
  ++health_.errors;
  health_.last_error =
      options_.path.string() + ":" + std::to_string(reader_.line_number()) + ": " + why;
  if (skip_log_throttle_.Allow(std::chrono::steady_clock::now())) {
    Log()->warn("skipped a frame: {} ({} skipped in all)", health_.last_error,
                health_.frames_skipped);
  }
}

void RecordingSource::Fail(const std::string& why) {
  ++health_.errors;
  health_.last_error = why;
  health_.state = SourceState::kFailed;
  health_.connected = false;
  Log()->error("hand recording stopped: {}", why);
}

}  // namespace handpick::sources
